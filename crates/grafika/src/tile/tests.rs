use super::*;
use crate::color::Rgba8;
use proptest::prelude::*;

/// A picture whose every pixel differs from its neighbours.
fn picture(w: u32, h: u32) -> Canvas {
    let mut c = Canvas::new(w, h).unwrap();
    for y in 0..h as i32 {
        for x in 0..w as i32 {
            c.set(
                x,
                y,
                Rgba8::new((x * 7) as u8, (y * 13) as u8, (x ^ y) as u8, 255),
            );
        }
    }
    c
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("grafika-tile-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn grids_are_the_most_square_divisors() {
    for (n, cols, rows) in [
        (1, 1, 1),
        (2, 1, 2),
        (4, 2, 2),
        (8, 2, 4),
        (16, 4, 4),
        (64, 8, 8),
        (7, 1, 7),
        (12, 3, 4),
    ] {
        let t = Tiling::new(n, 640, 480).unwrap();
        assert_eq!((t.columns, t.rows), (cols, rows), "{n}");
    }
    assert!(Tiling::new(0, 10, 10).is_err());
    assert!(Tiling::new(11, 10, 10)
        .unwrap_err()
        .to_string()
        .contains("1 × 11"));
    assert!(Tiling::new(4, 10, 10).unwrap().region(4).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// Any N, any size: the tiles cover every pixel exactly once, none is empty.
    #[test]
    fn tiles_cover_the_picture_once(n in 1u32..80, w in 1u32..300, h in 1u32..300) {
        let Ok(t) = Tiling::new(n, w, h) else {
            prop_assert!(t_too_many(n, w, h));
            return Ok(());
        };
        let mut hits = vec![0u8; (w * h) as usize];
        for i in 0..n {
            let r = t.region(i).unwrap();
            prop_assert!(r.width > 0 && r.height > 0);
            for y in r.y..r.y + r.height {
                for x in r.x..r.x + r.width {
                    hits[(y * w + x) as usize] += 1;
                }
            }
        }
        prop_assert!(hits.iter().all(|&k| k == 1));
    }
}

/// Whether `n` tiles need more columns or rows than a `w` × `h` picture has.
fn t_too_many(n: u32, w: u32, h: u32) -> bool {
    let c = (1..=n).rev().find(|c| c * c <= n && n % c == 0).unwrap();
    c > w || n / c > h
}

#[test]
fn tiles_merge_into_the_picture_in_any_order() {
    let dir = scratch("merge");
    let whole = picture(37, 23);
    for n in [1, 4, 6, 16] {
        let t = Tiling::new(n, 37, 23).unwrap();
        let mut paths = Vec::new();
        for i in (0..n).rev() {
            let r = t.region(i).unwrap();
            let piece = whole.region(r.x, r.y, r.width, r.height).unwrap();
            let path = dir.join(format!("{n}-{i}.png"));
            let h = write(&path, &piece, &t, i, "test-job").unwrap();
            assert_eq!(read(&path).unwrap().1, h);
            paths.push(path);
        }
        let merged = merge(&paths).unwrap();
        assert_eq!(merged.pixels(), whole.pixels(), "{n} tiles");
    }
}

#[test]
fn merge_names_what_is_missing_corrupt_or_foreign() {
    let dir = scratch("bad");
    let whole = picture(40, 30);
    let t = Tiling::new(4, 40, 30).unwrap();
    let mut paths = Vec::new();
    for i in 0..4 {
        let r = t.region(i).unwrap();
        let path = dir.join(format!("{i}.png"));
        write(
            &path,
            &whole.region(r.x, r.y, r.width, r.height).unwrap(),
            &t,
            i,
            "a",
        )
        .unwrap();
        paths.push(path);
    }
    // Missing: tile 2.
    let e = merge(&[&paths[0], &paths[1], &paths[3]]).unwrap_err();
    assert_eq!(e.missing, [2]);
    assert!(e.to_string().contains("missing tiles 2"), "{e}");
    // Truncated: tile 1's file cut in half.
    let bytes = std::fs::read(&paths[1]).unwrap();
    let cut = dir.join("cut.png");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let e = merge(&[&paths[0], &cut, &paths[2], &paths[3]]).unwrap_err();
    assert_eq!(e.missing, [1]);
    assert_eq!(e.corrupt.len(), 1);
    assert!(e.to_string().contains("cut.png"), "{e}");
    // Pixels changed after writing: the checksum says so.
    let (mut piece, h) = read(&paths[3]).unwrap();
    piece.set(0, 0, Rgba8::new(1, 2, 3, 4));
    let forged = dir.join("forged.png");
    piece
        .write_png_with_text(&forged, &[(KEYWORD, &h.to_text())])
        .unwrap();
    let e = merge(&[&paths[0], &paths[1], &paths[2], &forged]).unwrap_err();
    assert!(e.corrupt[0].1.contains("checksum"), "{e}");
    // Another job's tile, and a tile twice.
    let r = t.region(2).unwrap();
    let other = dir.join("other.png");
    write(
        &other,
        &whole.region(r.x, r.y, r.width, r.height).unwrap(),
        &t,
        2,
        "b",
    )
    .unwrap();
    let e = merge(&[&paths[0], &paths[1], &other, &paths[3], &paths[3]]).unwrap_err();
    assert_eq!(e.missing, [2]);
    assert_eq!(e.foreign.len(), 2, "{e}");
    // A PNG that is not a tile.
    let plain = dir.join("plain.png");
    whole.write_png(&plain).unwrap();
    assert!(merge(&[&plain])
        .unwrap_err()
        .to_string()
        .contains("not a tile"));
    assert!(merge::<&Path>(&[]).is_err());
}

#[test]
fn headers_read_back_and_bad_ones_are_refused() {
    let h = Header {
        index: 3,
        count: 16,
        region: Region {
            x: 10,
            y: 20,
            width: 30,
            height: 40,
        },
        image: (800, 600),
        checksum: 0x0123_4567_89ab_cdef,
        job: "scene.json:ray-trace".into(),
    };
    assert_eq!(Header::parse(&h.to_text()).unwrap(), h);
    for bad in [
        "",
        "tile=3 x=1",
        "tile=a/b x=0 y=0 width=1 height=1 image=1x1 checksum=0 job=j",
    ] {
        assert!(Header::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn regions_are_counted_from_the_top_left() {
    let c = picture(5, 4);
    let r = c.region(1, 0, 3, 2).unwrap();
    // The region's top-left is the picture's (1, 0) from the top: canvas row 3.
    assert_eq!(r.get(0, 1), c.get(1, 3));
    assert_eq!(r.get(2, 0), c.get(3, 2));
    assert!(c.region(3, 0, 3, 1).is_err());
    assert!(c.region(0, 0, 0, 1).is_err());
    assert!(c.region(u32::MAX, 0, 2, 1).is_err());
}
