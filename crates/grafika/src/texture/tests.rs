use proptest::prelude::*;

use super::*;

/// The specification's sampling written again, independently and in f64: a linear filter as
/// the tent weight max(0, 1 − |u − (x + ½)|) of every texel slot x near u, each slot wrapped
/// (or the border beyond the image), the mipmap level chosen by section 3.8.8's formulas.
mod spec {
    use super::super::{Dims, Filter, Image, Params, Texture, Wrap};

    fn u_of(s: f64, n: u32, wrap: Wrap) -> f64 {
        let n = f64::from(n);
        match wrap {
            Wrap::Repeat | Wrap::MirroredRepeat => n * s,
            Wrap::Clamp => n * s.clamp(0.0, 1.0),
            Wrap::ClampToEdge => n * s.clamp(0.5 / n, 1.0 - 0.5 / n),
            Wrap::ClampToBorder => n * s.clamp(-0.5 / n, 1.0 + 0.5 / n),
        }
    }

    /// Slot x of an axis of n texels: the texel, or `None` for the border colour.
    fn slot(x: i64, n: u32, wrap: Wrap) -> Option<i64> {
        let n = i64::from(n);
        match wrap {
            Wrap::Repeat => Some(((x % n) + n) % n),
            Wrap::MirroredRepeat => {
                // Slots 0..n forwards, n..2n backwards, and so on.
                let period = ((x % (2 * n)) + 2 * n) % (2 * n);
                Some(if period < n {
                    period
                } else {
                    2 * n - 1 - period
                })
            }
            Wrap::ClampToEdge => Some(x.max(0).min(n - 1)),
            Wrap::Clamp | Wrap::ClampToBorder => {
                if x >= 0 && x < n {
                    Some(x)
                } else {
                    None
                }
            }
        }
    }

    fn axes(t: &Texture) -> usize {
        match t.dims {
            Dims::One => 1,
            Dims::Two => 2,
            Dims::Three | Dims::Cube => 3,
        }
    }

    fn texel(img: &Image, p: &Params, axes: usize, x: [i64; 3]) -> [f64; 4] {
        let sizes = [img.width, img.height, img.depth];
        let mut at = [0i64; 3];
        for a in 0..axes {
            match slot(x[a], sizes[a], p.wrap[a]) {
                Some(i) => at[a] = i,
                None => return img.base.select(p.border).map(f64::from),
            }
        }
        let k = ((at[2] * i64::from(img.height) + at[1]) * i64::from(img.width) + at[0]) as usize;
        img.texels[k].map(f64::from)
    }

    pub fn filtered(t: &Texture, img: &Image, s: [f64; 3], linear: bool) -> [f64; 4] {
        let p = &t.params;
        let axes = axes(t);
        let sizes = [img.width, img.height, img.depth];
        let u: Vec<f64> = (0..axes).map(|a| u_of(s[a], sizes[a], p.wrap[a])).collect();
        if !linear {
            let mut x = [0i64; 3];
            for a in 0..axes {
                let n = f64::from(sizes[a]);
                let repeats = matches!(p.wrap[a], Wrap::Repeat | Wrap::MirroredRepeat);
                x[a] = if !repeats && u[a] == n {
                    sizes[a] as i64 - 1
                } else {
                    u[a].floor() as i64
                };
            }
            return texel(img, p, axes, x);
        }
        // Every slot combination within two of u on each axis, by its tent weight.
        let mut out = [0.0f64; 4];
        let ranges: Vec<Vec<(i64, f64)>> = (0..axes)
            .map(|a| {
                let base = u[a].floor() as i64;
                (base - 2..=base + 2)
                    .map(|x| (x, (1.0 - (u[a] - (x as f64 + 0.5)).abs()).max(0.0)))
                    .filter(|&(_, w)| w > 0.0)
                    .collect()
            })
            .collect();
        let mut walk = vec![0usize; axes];
        loop {
            let mut x = [0i64; 3];
            let mut w = 1.0;
            for a in 0..axes {
                let (xa, wa) = ranges[a][walk[a]];
                x[a] = xa;
                w *= wa;
            }
            let c = texel(img, p, axes, x);
            for k in 0..4 {
                out[k] += w * c[k];
            }
            // The next combination.
            let mut a = 0;
            loop {
                if a == axes {
                    return out;
                }
                walk[a] += 1;
                if walk[a] < ranges[a].len() {
                    break;
                }
                walk[a] = 0;
                a += 1;
            }
        }
    }

    pub fn sample(t: &Texture, s: [f64; 3], lambda: f64) -> [f64; 4] {
        let p = &t.params;
        let lambda = lambda.max(f64::from(p.lod.0)).min(f64::from(p.lod.1));
        let base = p.levels.0 as usize;
        let first = t.levels[base].as_ref().unwrap();
        let side = first.width.max(first.height).max(first.depth);
        let q = (base + (f64::from(side).log2().round() as usize)).min(p.levels.1 as usize);
        let c = if p.mag_filter == Filter::Linear
            && (p.min_filter == Filter::NearestMipmapNearest
                || p.min_filter == Filter::NearestMipmapLinear)
        {
            0.5
        } else {
            0.0
        };
        let level = |d: usize| t.levels[d].as_ref().unwrap();
        if lambda <= c {
            return filtered(t, first, s, p.mag_filter == Filter::Linear);
        }
        let linear_within = matches!(
            p.min_filter,
            Filter::Linear | Filter::LinearMipmapNearest | Filter::LinearMipmapLinear
        );
        match p.min_filter {
            Filter::Nearest | Filter::Linear => filtered(t, first, s, linear_within),
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                let at = base as f64 + lambda;
                let d = if lambda <= 0.5 {
                    base
                } else if at <= q as f64 + 0.5 {
                    (at + 0.5).ceil() as usize - 1
                } else {
                    q
                };
                filtered(t, level(d), s, linear_within)
            }
            _ => {
                let at = base as f64 + lambda;
                if at >= q as f64 {
                    return filtered(t, level(q), s, linear_within);
                }
                let d1 = at.floor() as usize;
                let f = lambda - lambda.floor();
                let (a, b) = (
                    filtered(t, level(d1), s, linear_within),
                    filtered(t, level(d1 + 1), s, linear_within),
                );
                [0, 1, 2, 3].map(|k| (1.0 - f) * a[k] + f * b[k])
            }
        }
    }
}

const FILTERS: [Filter; 6] = [
    Filter::Nearest,
    Filter::Linear,
    Filter::NearestMipmapNearest,
    Filter::LinearMipmapNearest,
    Filter::NearestMipmapLinear,
    Filter::LinearMipmapLinear,
];
const WRAPS: [Wrap; 5] = [
    Wrap::Repeat,
    Wrap::Clamp,
    Wrap::ClampToEdge,
    Wrap::ClampToBorder,
    Wrap::MirroredRepeat,
];

/// A random complete texture: `dims`, level 0 of 2^log2 sides, every level down to 1 × 1 of
/// random texels, random parameters.
fn texture(dims: Dims, log2: [u32; 3], seed: u64, pick: [usize; 6], lod: (f32, f32)) -> Texture {
    let mut x = seed | 1;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 40) as f32 / (1u64 << 24) as f32
    };
    let axes = match dims {
        Dims::One => 1,
        Dims::Two => 2,
        Dims::Three | Dims::Cube => 3,
    };
    let mut size = [1u32; 3];
    for a in 0..axes {
        size[a] = 1 << log2[a];
    }
    let mut t = Texture::new(dims);
    loop {
        let n = (size[0] * size[1] * size[2]) as usize;
        let texels = (0..n).map(|_| [next(), next(), next(), next()]).collect();
        t.levels.push(Some(
            Image::new(size[0], size[1], size[2], Base::Rgba, texels).unwrap(),
        ));
        if size.iter().all(|&s| s == 1) {
            break;
        }
        size = size.map(|s| (s / 2).max(1));
    }
    let top = t.levels.len() as u32 - 1;
    t.params = Params {
        min_filter: FILTERS[pick[0] % 6],
        mag_filter: [Filter::Nearest, Filter::Linear][pick[1] % 2],
        wrap: [WRAPS[pick[2] % 5], WRAPS[pick[3] % 5], WRAPS[pick[4] % 5]],
        border: [next(), next(), next(), next()],
        lod,
        levels: (0, [top, 1000, top.saturating_sub(1)][pick[5] % 3]),
        generate_mipmap: false,
    };
    t
}

/// Whether u = n·s lies within `eps` of a texel boundary (for nearest) or of a texel centre
/// (where linear filtering changes texels) on some axis of some level: there f32 and f64 may
/// round to different texels, both right.
fn near_a_boundary(t: &Texture, s: [f32; 3]) -> bool {
    let axes = match t.dims {
        Dims::One => 1,
        Dims::Two => 2,
        Dims::Three | Dims::Cube => 3,
    };
    t.levels.iter().flatten().any(|img| {
        let sizes = [img.width, img.height, img.depth];
        (0..axes).any(|a| {
            let u = f64::from(s[a]) * f64::from(sizes[a]);
            let d = |v: f64| (v - v.round()).abs() < 1e-3;
            d(u) || d(u - 0.5) || s[a].abs() > 4.0
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn sampling_equals_the_specification_in_f64(
        dims in 0usize..3,
        log2 in prop::array::uniform3(0u32..4),
        seed in any::<u64>(),
        pick in prop::array::uniform6(0usize..30),
        s in prop::array::uniform3(-2.5f32..2.5),
        // λ away from the integers and halves where the level choice switches.
        lambda_eighths in -24i32..48,
        lod in (-3i32..2, 0i32..6),
    ) {
        let dims = [Dims::One, Dims::Two, Dims::Three][dims];
        let lod = (lod.0 as f32 - 0.03125, (lod.0 + lod.1) as f32 + 0.03125);
        let t = texture(dims, log2, seed, pick, lod);
        prop_assume!(!near_a_boundary(&t, s));
        let lambda = lambda_eighths as f32 / 8.0 + 1.0 / 16.0;
        prop_assert!(t.is_complete());
        let got = t.sample(s, lambda).unwrap();
        let want = spec::sample(&t, s.map(f64::from), f64::from(lambda));
        for k in 0..4 {
            prop_assert!((f64::from(got[k]) - want[k]).abs() < 1e-4, "{:?} vs {:?} at {:?} λ {}", got, want, s, lambda);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The prepared path of 2D textures repeated on both axes gives the general path's texel
    /// bit for bit: every filter, base and max level, LOD clamp, coordinates far out (where
    /// its four-lane floor hands over to the scalar one) and any λ, NaN included.
    #[test]
    fn prepared_repeat_sampling_is_the_general_sampling_bit_for_bit(
        log2 in prop::array::uniform2(0u32..6),
        seed in any::<u64>(),
        pick in prop::array::uniform6(0usize..30),
        base in 0u32..3,
        s in prop::array::uniform2(prop_oneof![
            -3.0f32..3.0,
            -1.0e9f32..1.0e9,
            Just(f32::NAN),
            Just(f32::INFINITY),
            Just(0.5f32),
        ]),
        lambda in prop_oneof![-6.0f32..9.0, Just(f32::NAN), Just(0.5f32), Just(1.0f32)],
        lod in (-3i32..2, 0i32..6),
    ) {
        let lod = (lod.0 as f32, (lod.0 + lod.1) as f32 + 0.25);
        let mut t = texture(Dims::Two, [log2[0], log2[1], 0], seed, pick, lod);
        t.params.wrap = [Wrap::Repeat; 3];
        t.params.levels.0 = base.min(t.params.levels.1);
        prop_assume!(t.is_complete());
        let plan = t.repeat_2d().expect("a complete repeated power-of-two 2D texture");
        let got = t.sample_repeat_2d(&plan, s[0], s[1], lambda);
        let want = t.sample_complete([s[0], s[1], 0.0], lambda);
        prop_assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "at {:?} λ {}", s, lambda);
    }
}

#[test]
fn only_repeated_power_of_two_2d_textures_are_prepared() {
    let image = |w, h| Image::new(w, h, 1, Base::Rgba, vec![[0.5; 4]; (w * h) as usize]).unwrap();
    let mut t = Texture::new(Dims::Two);
    t.params.min_filter = Filter::Linear;
    t.levels.push(Some(image(4, 2)));
    assert!(t.repeat_2d().is_some());
    t.params.wrap[1] = Wrap::ClampToEdge;
    assert!(t.repeat_2d().is_none(), "clamped on t");
    t.params.wrap[1] = Wrap::Repeat;
    t.levels[0] = Some(image(6, 2));
    assert!(t.repeat_2d().is_none(), "not a power of two");
    t.levels.clear();
    assert!(t.repeat_2d().is_none(), "incomplete");
    let mut cube = Texture::new(Dims::Three);
    cube.levels.push(Some(
        Image::new(2, 2, 2, Base::Rgba, vec![[0.5; 4]; 8]).unwrap(),
    ));
    cube.params.min_filter = Filter::Linear;
    assert!(cube.repeat_2d().is_none(), "3D");
}

#[test]
fn completeness_follows_the_levels() {
    let img = |n: u32| {
        Image::new(
            n,
            n,
            1,
            Base::Rgb,
            vec![[0.5, 0.5, 0.5, 1.0]; (n * n) as usize],
        )
        .unwrap()
    };
    let mut t = Texture::new(Dims::Two);
    assert!(!t.is_complete(), "no image");
    t.levels.push(Some(img(4)));
    assert!(!t.is_complete(), "mipmapped without levels 1 and 2");
    t.params.min_filter = Filter::Linear;
    assert!(t.is_complete());
    t.params.min_filter = Filter::LinearMipmapLinear;
    t.levels.push(Some(img(2)));
    t.levels.push(Some(img(2)));
    assert!(!t.is_complete(), "level 2 of the wrong size");
    t.levels[2] = Some(img(1));
    assert!(t.is_complete());
    assert_eq!(t.last_level(), 2);
    t.params.levels.1 = 1;
    assert_eq!(t.last_level(), 1);
    assert!(Image::new(0, 1, 1, Base::Rgb, vec![]).is_err());
    assert!(Image::new(2, 2, 1, Base::Rgb, vec![[0.0; 4]; 3]).is_err());
    // An incomplete texture samples as no texture.
    t.levels.truncate(1);
    t.params.levels.1 = 1000;
    assert_eq!(t.sample([0.5, 0.5, 0.0], 0.0), None);
}

/// A magnified 2 × 2 checkerboard: nearest keeps the squares, linear blends them at the
/// middle; REPEAT wraps to the opposite edge, CLAMP_TO_EDGE stays on it, CLAMP_TO_BORDER
/// reaches the border colour.
#[test]
fn a_checkerboard_magnified_by_hand() {
    let (b, w) = ([0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 1.0, 1.0]);
    let mut t = Texture::new(Dims::Two);
    t.levels.push(Some(
        Image::new(2, 2, 1, Base::Rgb, vec![b, w, w, b]).unwrap(),
    ));
    t.params.min_filter = Filter::Nearest;
    t.params.mag_filter = Filter::Nearest;
    assert_eq!(t.sample([0.25, 0.25, 0.0], -2.0), Some(b));
    assert_eq!(t.sample([0.75, 0.25, 0.0], -2.0), Some(w));
    assert_eq!(t.sample([1.25, 0.25, 0.0], -2.0), Some(b), "repeat");
    t.params.mag_filter = Filter::Linear;
    assert_eq!(t.sample([0.5, 0.5, 0.0], -2.0), Some([0.5, 0.5, 0.5, 1.0]));
    // At s = 0 under REPEAT the left texel's neighbour is the right edge's: half and half.
    assert_eq!(t.sample([0.0, 0.25, 0.0], -2.0), Some([0.5, 0.5, 0.5, 1.0]));
    t.params.wrap = [Wrap::ClampToEdge; 3];
    assert_eq!(t.sample([0.0, 0.25, 0.0], -2.0), Some(b));
    t.params.wrap = [Wrap::ClampToBorder; 3];
    t.params.border = [1.0, 0.0, 0.0, 1.0];
    assert_eq!(
        t.sample([-1.0, -1.0, 0.0], -2.0),
        Some([1.0, 0.0, 0.0, 1.0])
    );
}

/// The border colour is taken in the texture's base format: piglit's texwrap formats
/// bordercolor found the RGBA border returned as it is for an intensity texture.
#[test]
fn the_border_colour_takes_the_base_format() {
    let border = [0.1, 0.9, 0.5, 0.8];
    for (base, want) in [
        (Base::Intensity, [0.1; 4]),
        (Base::Luminance, [0.1, 0.1, 0.1, 1.0]),
        (Base::LuminanceAlpha, [0.1, 0.1, 0.1, 0.8]),
        (Base::Alpha, [0.0, 0.0, 0.0, 0.8]),
        (Base::Rgb, [0.1, 0.9, 0.5, 1.0]),
        (Base::Rgba, border),
    ] {
        for dims in [Dims::One, Dims::Two, Dims::Three] {
            let mut t = Texture::new(dims);
            t.levels.push(Some(
                Image::new(1, 1, 1, base, vec![[0.0, 0.0, 0.0, 1.0]]).unwrap(),
            ));
            t.params.min_filter = Filter::Nearest;
            t.params.wrap = [Wrap::ClampToBorder; 3];
            t.params.border = border;
            assert_eq!(
                t.sample([-1.0, -1.0, -1.0], -2.0),
                Some(want),
                "{base:?} {dims:?}"
            );
        }
    }
}

#[test]
fn lambda_is_log2_of_the_longer_derivative() {
    assert_eq!(lambda([2.0, 0.0, 0.0], [0.0, 1.0, 0.0]), 1.0);
    assert_eq!(lambda([0.5, 0.0, 0.0], [0.0, 0.25, 0.0]), -1.0);
    assert_eq!(lambda([3.0, 4.0, 0.0], [0.0, 0.0, 0.0]), 5f32.log2());
}

#[test]
fn client_images_become_texels_of_their_internal_format() {
    use crate::gl::consts as gl;
    use crate::pixels::{Layout, Store};
    let store = Store {
        alignment: 1,
        ..Store::default()
    };
    // A 2 × 1 RGB byte image as LUMINANCE (from red), ALPHA, INTENSITY and RGBA.
    let layout = Layout::new(store, 2, 1, 1, gl::RGB, gl::UNSIGNED_BYTE).unwrap();
    let data = [255, 0, 0, 51, 102, 153];
    let tex = |f: u32| Image::from_client(f as i32, &layout, [2, 1, 1], &data).unwrap();
    assert_eq!(
        tex(gl::LUMINANCE).texels,
        [[1.0, 1.0, 1.0, 1.0], [0.2, 0.2, 0.2, 1.0]]
    );
    assert_eq!(
        tex(gl::ALPHA).texels,
        [[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]]
    );
    assert_eq!(tex(gl::INTENSITY).texels[1], [0.2; 4]);
    assert_eq!(tex(3).texels[1], [0.2, 0.4, 0.6, 1.0]);
    assert_eq!(tex(gl::RGBA8).base, Base::Rgba);
    // OpenGL 1.3's generic compressed formats are kept as their base formats.
    assert_eq!(tex(gl::COMPRESSED_RGB).texels[1], [0.2, 0.4, 0.6, 1.0]);
    assert_eq!(tex(gl::COMPRESSED_INTENSITY).texels[1], [0.2; 4]);
    assert_eq!(
        tex(gl::COMPRESSED_LUMINANCE_ALPHA).base,
        Base::LuminanceAlpha
    );
    // Errors: a size not a power of two, an unknown internal format, too little data.
    let three = Layout::new(store, 3, 1, 1, gl::RGB, gl::UNSIGNED_BYTE).unwrap();
    assert_eq!(
        Image::from_client(gl::RGB as i32, &three, [3, 1, 1], &[0; 9]),
        Err(gl::INVALID_VALUE)
    );
    assert_eq!(
        Image::from_client(0x1234, &layout, [2, 1, 1], &data),
        Err(gl::INVALID_VALUE)
    );
    assert_eq!(
        Image::from_client(gl::RGB as i32, &layout, [2, 1, 1], &data[..4]),
        Err(gl::INVALID_OPERATION)
    );
    // 16-bit formats keep 16 bits; 8-bit ones round to 1/255.
    let short = Layout::new(store, 1, 1, 1, gl::LUMINANCE, gl::UNSIGNED_SHORT).unwrap();
    let v = 1000u16.to_ne_bytes();
    let l16 = Image::from_client(gl::LUMINANCE16 as i32, &short, [1, 1, 1], &v).unwrap();
    assert!((f64::from(l16.texels[0][0]) - 1000.0 / 65535.0).abs() < 1e-7);
    let l8 = Image::from_client(gl::LUMINANCE8 as i32, &short, [1, 1, 1], &v).unwrap();
    assert_eq!(l8.texels[0][0], (4.0f64 / 255.0) as f32);
}
