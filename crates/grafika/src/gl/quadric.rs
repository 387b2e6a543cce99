//! GLU quadrics (GLU 1.3 §6): gluSphere, gluCylinder, gluDisk and gluPartialDisk as the SGI GLU
//! that Mesa ships draws them — the same primitives (fans at a sphere's poles, quad strips,
//! line strips, points), vertices, normals per draw style, normal mode and orientation, with
//! angles and products in single precision where GLU keeps them, so pictures match.
//!
//! A [`Quadric`] holds what gluQuadricDrawStyle, gluQuadricNormals, gluQuadricOrientation and
//! gluQuadricTexture set; a rejected parameter (GLU_INVALID_ENUM) or size (GLU_INVALID_VALUE)
//! is kept for [`Quadric::take_error`] (GLU reports it to the GLU_ERROR callback) and draws
//! nothing. Subdivisions are capped at 239, as GLU's caches are.

use super::Context;
use std::f64::consts::PI;

/// GLU's enumerants (`gl/glu_consts.rs`).
pub use super::glu_consts as consts;
use consts::*;

/// GLU's cache size: at most 239 slices (and stacks, for the sphere).
const CACHE: i32 = 240;

/// gluQuadricDrawStyle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawStyle {
    /// GLU_FILL (the default).
    Fill,
    /// GLU_LINE: every subdivision edge.
    Line,
    /// GLU_SILHOUETTE: the edges that are not between coplanar faces.
    Silhouette,
    /// GLU_POINT: the vertices.
    Point,
}

/// gluQuadricNormals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Normals {
    /// GLU_SMOOTH (the default): one per vertex.
    Smooth,
    /// GLU_FLAT: one per face.
    Flat,
    /// GLU_NONE.
    None,
}

/// A GLU quadric object (gluNewQuadric).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Quadric {
    /// The draw style.
    pub draw_style: DrawStyle,
    /// The normal mode.
    pub normals: Normals,
    /// GLU_INSIDE when true: normals point inwards and the winding is reversed.
    pub inside: bool,
    /// gluQuadricTexture: texture coordinates for filled spheres (GLU's s = 1 − i/slices,
    /// t = 1 − j/stacks), cylinders (s = 1 − i/slices, t = j/stacks) and disks (the disk's
    /// plane mapped onto the unit square); the line and point styles do not make them yet.
    /// GLU draws a textured sphere's poles as quad strips instead of fans, and so does this.
    pub texture: bool,
    error: Option<u32>,
}

impl Default for Quadric {
    fn default() -> Quadric {
        Quadric::new()
    }
}

impl Quadric {
    /// gluNewQuadric: GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture coordinates.
    pub fn new() -> Quadric {
        Quadric {
            draw_style: DrawStyle::Fill,
            normals: Normals::Smooth,
            inside: false,
            texture: false,
            error: None,
        }
    }

    /// The last GLU error (GLU_INVALID_ENUM, GLU_INVALID_VALUE), cleared.
    pub fn take_error(&mut self) -> Option<u32> {
        self.error.take()
    }

    /// gluQuadricDrawStyle(style).
    pub fn set_draw_style(&mut self, style: u32) {
        self.draw_style = match style {
            GLU_FILL => DrawStyle::Fill,
            GLU_LINE => DrawStyle::Line,
            GLU_SILHOUETTE => DrawStyle::Silhouette,
            GLU_POINT => DrawStyle::Point,
            _ => return self.error = Some(GLU_INVALID_ENUM),
        }
    }

    /// gluQuadricNormals(normals).
    pub fn set_normals(&mut self, normals: u32) {
        self.normals = match normals {
            GLU_SMOOTH => Normals::Smooth,
            GLU_FLAT => Normals::Flat,
            GLU_NONE => Normals::None,
            _ => return self.error = Some(GLU_INVALID_ENUM),
        }
    }

    /// gluQuadricOrientation(orientation).
    pub fn set_orientation(&mut self, orientation: u32) {
        self.inside = match orientation {
            GLU_OUTSIDE => false,
            GLU_INSIDE => true,
            _ => return self.error = Some(GLU_INVALID_ENUM),
        }
    }

    /// gluQuadricTexture(flag).
    pub fn set_texture(&mut self, flag: bool) {
        self.texture = flag;
    }
}

/// sin and cos of an angle GLU keeps as a float.
fn sin_cos(angle: f64) -> (f32, f32) {
    let a = f64::from(angle as f32);
    (a.sin() as f32, a.cos() as f32)
}

/// The radius of ring `j` of `n` from `outer` towards `outer − delta`, in GLU's precision.
fn ring_radius(outer: f64, delta: f32, j: i32, n: i32) -> f32 {
    (outer - f64::from(delta * (j as f32 / n as f32))) as f32
}

impl Context {
    fn n3(&mut self, x: f32, y: f32, z: f32) {
        self.normal3(x.into(), y.into(), z.into());
    }

    fn v3(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4(x.into(), y.into(), z.into(), 1.0);
    }

    /// gluSphere(quadric, radius, slices, stacks): centred at the origin, its axis along z,
    /// slices around z and stacks from +z to −z.
    pub fn glu_sphere(&mut self, q: &mut Quadric, radius: f64, slices: i32, stacks: i32) {
        let (slices, stacks) = (slices.min(CACHE - 1), stacks.min(CACHE - 1));
        if slices < 2 || stacks < 1 || radius.is_nan() || radius < 0.0 {
            q.error = Some(GLU_INVALID_VALUE);
            return;
        }
        let (ns, nt) = (slices as usize, stacks as usize);
        let sign = if q.inside { -1.0 } else { 1.0 };
        // 1a/1b: around and down; 2: vertex normals; 3: face normals (half a step back).
        let (mut sin1a, mut cos1a) = (vec![0.0f32; ns + 1], vec![0.0f32; ns + 1]);
        let (mut sin3a, mut cos3a) = (vec![0.0f32; ns + 1], vec![0.0f32; ns + 1]);
        for i in 0..ns {
            (sin1a[i], cos1a[i]) = sin_cos(2.0 * PI * i as f64 / f64::from(slices));
            (sin3a[i], cos3a[i]) = sin_cos(2.0 * PI * (i as f64 - 0.5) / f64::from(slices));
        }
        let (mut sin1b, mut cos1b) = (vec![0.0f32; nt + 1], vec![0.0f32; nt + 1]);
        let (mut sin2b, mut cos2b) = (vec![0.0f32; nt + 1], vec![0.0f32; nt + 1]);
        let (mut sin3b, mut cos3b) = (vec![0.0f32; nt + 1], vec![0.0f32; nt + 1]);
        for j in 0..=nt {
            let a = f64::from((PI * j as f64 / f64::from(stacks)) as f32);
            (sin2b[j], cos2b[j]) = ((sign * a.sin()) as f32, (sign * a.cos()) as f32);
            (sin1b[j], cos1b[j]) = ((radius * a.sin()) as f32, (radius * a.cos()) as f32);
            let a3 = f64::from((PI * (j as f64 - 0.5) / f64::from(stacks)) as f32);
            (sin3b[j], cos3b[j]) = ((sign * a3.sin()) as f32, (sign * a3.cos()) as f32);
        }
        // Make sure it comes to a point.
        sin1b[0] = 0.0;
        sin1b[nt] = 0.0;
        (sin1a[ns], cos1a[ns]) = (sin1a[0], cos1a[0]);
        (sin3a[ns], cos3a[ns]) = (sin3a[0], cos3a[0]);
        let (sin2a, cos2a) = (&sin1a, &cos1a);
        let r = radius as f32;
        let (outside, smooth, flat) = (
            !q.inside,
            q.normals == Normals::Smooth,
            q.normals == Normals::Flat,
        );
        match q.draw_style {
            DrawStyle::Fill => {
                let (start, finish) = if q.texture { (0, nt) } else { (1, nt - 1) };
                if !q.texture {
                    // The poles as fans: +z first, then −z.
                    for top in [true, false] {
                        let (ring, apex) = if top { (1, r) } else { (nt - 1, -r) };
                        let (s2, z) = (sin1b[ring], cos1b[ring]);
                        let (s3, c3) = match (flat, top) {
                            (true, true) => (sin3b[1], cos3b[1]),
                            (true, false) => (sin3b[nt], cos3b[nt]),
                            _ => (sin2b[ring], cos2b[ring]),
                        };
                        if smooth {
                            // GLU indexes the slice table by the pole's stack (0 or `stacks`);
                            // past the slices it reads beyond its table, here the last entry.
                            let pole = if top { 0 } else { nt };
                            let k = pole.min(ns);
                            self.n3(sin2a[k] * sin2b[pole], cos2a[k] * sin2b[pole], cos2b[pole]);
                        }
                        self.begin(super::consts::TRIANGLE_FAN);
                        self.v3(0.0, 0.0, apex);
                        // The fan goes clockwise (seen from outside) for the top pole from
                        // outside and for the bottom pole from inside.
                        let descending = top == outside;
                        for step in 0..=ns {
                            let i = if descending { ns - step } else { step };
                            if smooth {
                                self.n3(sin2a[i] * s3, cos2a[i] * s3, c3);
                            } else if flat {
                                if descending {
                                    if i != ns {
                                        self.n3(sin3a[i + 1] * s3, cos3a[i + 1] * s3, c3);
                                    }
                                } else {
                                    self.n3(sin3a[i] * s3, cos3a[i] * s3, c3);
                                }
                            }
                            self.v3(s2 * sin1a[i], s2 * cos1a[i], z);
                        }
                        self.end();
                    }
                }
                for j in start..finish {
                    let (z_low, z_high) = (cos1b[j], cos1b[j + 1]);
                    let (s1, s2) = (sin1b[j], sin1b[j + 1]);
                    let ((s3, c3), (s4, c4)) = if flat {
                        ((0.0, 0.0), (sin3b[j + 1], cos3b[j + 1]))
                    } else if outside {
                        ((sin2b[j + 1], cos2b[j + 1]), (sin2b[j], cos2b[j]))
                    } else {
                        ((sin2b[j], cos2b[j]), (sin2b[j + 1], cos2b[j + 1]))
                    };
                    // GLU's texture coordinates: s = 1 − i/slices, t = 1 − j/stacks.
                    let tex = |c: &mut Context, i: usize, j: usize| {
                        if q.texture {
                            let s = 1.0 - i as f32 / slices as f32;
                            c.tex_coord2(s, 1.0 - j as f32 / stacks as f32);
                        }
                    };
                    self.begin(super::consts::QUAD_STRIP);
                    for i in 0..=ns {
                        if smooth {
                            self.n3(sin2a[i] * s3, cos2a[i] * s3, c3);
                        }
                        if outside {
                            tex(self, i, j + 1);
                            self.v3(s2 * sin1a[i], s2 * cos1a[i], z_high);
                        } else {
                            tex(self, i, j);
                            self.v3(s1 * sin1a[i], s1 * cos1a[i], z_low);
                        }
                        if smooth {
                            self.n3(sin2a[i] * s4, cos2a[i] * s4, c4);
                        } else if flat {
                            self.n3(sin3a[i] * s4, cos3a[i] * s4, c4);
                        }
                        if outside {
                            tex(self, i, j);
                            self.v3(s1 * sin1a[i], s1 * cos1a[i], z_low);
                        } else {
                            tex(self, i, j + 1);
                            self.v3(s2 * sin1a[i], s2 * cos1a[i], z_high);
                        }
                    }
                    self.end();
                }
            }
            DrawStyle::Point => {
                self.begin(super::consts::POINTS);
                for j in 0..=nt {
                    for i in 0..ns {
                        if q.normals != Normals::None {
                            self.n3(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                        }
                        self.v3(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
                    }
                }
                self.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                // The stacks' circles, then the slices' half circles.
                for j in 1..nt {
                    self.begin(super::consts::LINE_STRIP);
                    for i in 0..=ns {
                        if flat {
                            self.n3(sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j]);
                        } else if smooth {
                            self.n3(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                        }
                        self.v3(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
                    }
                    self.end();
                }
                for i in 0..ns {
                    self.begin(super::consts::LINE_STRIP);
                    for j in 0..=nt {
                        if flat {
                            self.n3(sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j]);
                        } else if smooth {
                            self.n3(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                        }
                        self.v3(sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j]);
                    }
                    self.end();
                }
            }
        }
    }

    /// gluCylinder(quadric, base, top, height, slices, stacks): along +z from z = 0 (radius
    /// `base`) to z = height (radius `top`), without end caps.
    #[allow(clippy::too_many_arguments)]
    pub fn glu_cylinder(
        &mut self,
        q: &mut Quadric,
        base: f64,
        top: f64,
        height: f64,
        slices: i32,
        stacks: i32,
    ) {
        let slices = slices.min(CACHE - 1);
        let bad = |v: f64| v.is_nan() || v < 0.0;
        if slices < 2 || stacks < 1 || bad(base) || bad(top) || bad(height) {
            q.error = Some(GLU_INVALID_VALUE);
            return;
        }
        let delta = (base - top) as f32;
        let length = (f64::from(delta * delta) + height * height).sqrt() as f32;
        if length == 0.0 || !length.is_finite() {
            q.error = Some(GLU_INVALID_VALUE);
            return;
        }
        let ns = slices as usize;
        let z_normal = delta / length;
        let ratio = (height / f64::from(length)) as f32;
        let sign = if q.inside { -1.0f64 } else { 1.0 };
        let (mut sin, mut cos) = (vec![0.0f32; ns + 1], vec![0.0f32; ns + 1]);
        let (mut sin2, mut cos2) = (vec![0.0f32; ns + 1], vec![0.0f32; ns + 1]);
        let (mut sin3, mut cos3) = (vec![0.0f32; ns + 1], vec![0.0f32; ns + 1]);
        // Normals: the side's slope (ratio, z_normal) turned to each slice (2) or to the
        // middle of each face (3).
        let k = sign * f64::from(ratio);
        for i in 0..ns {
            let a = f64::from((2.0 * PI * i as f64 / f64::from(slices)) as f32);
            (sin[i], cos[i]) = (a.sin() as f32, a.cos() as f32);
            (sin2[i], cos2[i]) = ((k * a.sin()) as f32, (k * a.cos()) as f32);
            let a3 = f64::from((2.0 * PI * (i as f64 - 0.5) / f64::from(slices)) as f32);
            (sin3[i], cos3[i]) = ((k * a3.sin()) as f32, (k * a3.cos()) as f32);
        }
        (sin[ns], cos[ns]) = (sin[0], cos[0]);
        (sin2[ns], cos2[ns]) = (sin2[0], cos2[0]);
        (sin3[ns], cos3[ns]) = (sin3[0], cos3[0]);
        let z_at = |j: i32| (f64::from(j) * height / f64::from(stacks)) as f32;
        let r_at = |j: i32| ring_radius(base, delta, j, stacks);
        let normal = |c: &mut Context, i: usize| match q.normals {
            Normals::Flat => c.n3(sin3[i], cos3[i], z_normal),
            Normals::Smooth => c.n3(sin2[i], cos2[i], z_normal),
            Normals::None => {}
        };
        let ring = |c: &mut Context, j: i32| {
            let (z, r) = (z_at(j), r_at(j));
            c.begin(super::consts::LINE_STRIP);
            for i in 0..=ns {
                normal(c, i);
                c.v3(r * sin[i], r * cos[i], z);
            }
            c.end();
        };
        match q.draw_style {
            DrawStyle::Fill => {
                for j in 0..stacks {
                    let (z_low, z_high) = (z_at(j), z_at(j + 1));
                    let (r_low, r_high) = (r_at(j), r_at(j + 1));
                    // GLU's texture coordinates: s = 1 − i/slices, t = j/stacks.
                    let (t_low, t_high) =
                        (j as f32 / stacks as f32, (j + 1) as f32 / stacks as f32);
                    self.begin(super::consts::QUAD_STRIP);
                    for i in 0..=ns {
                        normal(self, i);
                        let low = ([r_low * sin[i], r_low * cos[i], z_low], t_low);
                        let high = ([r_high * sin[i], r_high * cos[i], z_high], t_high);
                        let (a, b) = if q.inside { (high, low) } else { (low, high) };
                        let s = 1.0 - i as f32 / slices as f32;
                        for (v, t) in [a, b] {
                            if q.texture {
                                self.tex_coord2(s, t);
                            }
                            self.v3(v[0], v[1], v[2]);
                        }
                    }
                    self.end();
                }
            }
            DrawStyle::Point => {
                self.begin(super::consts::POINTS);
                for i in 0..ns {
                    if q.normals != Normals::None {
                        self.n3(sin2[i], cos2[i], z_normal);
                    }
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        self.v3(r * sin[i], r * cos[i], z);
                    }
                }
                self.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                if q.draw_style == DrawStyle::Line {
                    for j in 1..stacks {
                        ring(self, j);
                    }
                }
                ring(self, 0);
                ring(self, stacks);
                for i in 0..ns {
                    if q.normals != Normals::None {
                        self.n3(sin2[i], cos2[i], 0.0);
                    }
                    self.begin(super::consts::LINE_STRIP);
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        self.v3(r * sin[i], r * cos[i], z);
                    }
                    self.end();
                }
            }
        }
    }

    /// gluDisk(quadric, inner, outer, slices, loops): in the plane z = 0, facing +z.
    pub fn glu_disk(&mut self, q: &mut Quadric, inner: f64, outer: f64, slices: i32, loops: i32) {
        self.glu_partial_disk(q, inner, outer, slices, loops, 0.0, 360.0);
    }

    /// gluPartialDisk(quadric, inner, outer, slices, loops, start, sweep): the sector from
    /// `start` degrees (clockwise from +y) through `sweep` degrees.
    #[allow(clippy::too_many_arguments)]
    pub fn glu_partial_disk(
        &mut self,
        q: &mut Quadric,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
        start: f64,
        sweep: f64,
    ) {
        let slices = slices.min(CACHE - 1);
        if slices < 2
            || loops < 1
            || outer.is_nan()
            || inner.is_nan()
            || outer <= 0.0
            || inner < 0.0
            || inner > outer
            || !outer.is_finite()
            || !start.is_finite()
            || sweep.is_nan()
        {
            q.error = Some(GLU_INVALID_VALUE);
            return;
        }
        // GLU's clamping, including its turning a sweep below −360° into +360°.
        let (mut start, mut sweep) = (start, sweep);
        if !(-360.0..=360.0).contains(&sweep) {
            sweep = 360.0;
        }
        if sweep < 0.0 {
            start += sweep;
            sweep = -sweep;
        }
        let ns = slices as usize;
        let full = sweep == 360.0;
        let slices2 = if full { ns } else { ns + 1 };
        let delta = (outer - inner) as f32;
        let offset = (start / 180.0 * PI) as f32;
        let (mut sin, mut cos) = (vec![0.0f32; ns + 1], vec![0.0f32; ns + 1]);
        for i in 0..=ns {
            let a = f64::from(offset) + PI * sweep / 180.0 * i as f64 / f64::from(slices);
            (sin[i], cos[i]) = sin_cos(a);
        }
        if full {
            (sin[ns], cos[ns]) = (sin[0], cos[0]);
        }
        if q.normals != Normals::None {
            self.n3(0.0, 0.0, if q.inside { -1.0 } else { 1.0 });
        }
        let r_at = |j: i32| ring_radius(outer, delta, j, loops);
        let circle = |c: &mut Context, r: f32| {
            c.begin(super::consts::LINE_STRIP);
            for i in 0..=ns {
                c.v3(r * sin[i], r * cos[i], 0.0);
            }
            c.end();
        };
        let spoke = |c: &mut Context, i: usize| {
            c.begin(super::consts::LINE_STRIP);
            for j in 0..=loops {
                let r = r_at(j);
                c.v3(r * sin[i], r * cos[i], 0.0);
            }
            c.end();
        };
        match q.draw_style {
            DrawStyle::Fill => {
                // GLU's texture coordinates: the point at radius r and angle a maps to
                // (0.5 + r/2R · sin a, 0.5 + r/2R · cos a), R the outer radius.
                let outer_f = outer as f32;
                let point = |c: &mut Context, r: f32, i: usize| {
                    if q.texture {
                        let k = r / outer_f / 2.0;
                        c.tex_coord2(k * sin[i] + 0.5, k * cos[i] + 0.5);
                    }
                    c.v3(r * sin[i], r * cos[i], 0.0);
                };
                let finish = if inner == 0.0 {
                    // The innermost ring as a fan about the centre.
                    let r = r_at(loops - 1);
                    self.begin(super::consts::TRIANGLE_FAN);
                    if q.texture {
                        self.tex_coord2(0.5, 0.5);
                    }
                    self.v3(0.0, 0.0, 0.0);
                    for step in 0..=ns {
                        let i = if q.inside { step } else { ns - step };
                        point(self, r, i);
                    }
                    self.end();
                    loops - 1
                } else {
                    loops
                };
                for j in 0..finish {
                    let (r_low, r_high) = (r_at(j), r_at(j + 1));
                    self.begin(super::consts::QUAD_STRIP);
                    for i in 0..=ns {
                        let (a, b) = if q.inside {
                            (r_high, r_low)
                        } else {
                            (r_low, r_high)
                        };
                        point(self, a, i);
                        point(self, b, i);
                    }
                    self.end();
                }
            }
            DrawStyle::Point => {
                self.begin(super::consts::POINTS);
                for i in 0..slices2 {
                    for j in 0..=loops {
                        let r = r_at(j);
                        self.v3(r * sin[i], r * cos[i], 0.0);
                    }
                }
                self.end();
            }
            DrawStyle::Line => {
                if inner == outer {
                    // GLU multiplies in double precision here.
                    self.begin(super::consts::LINE_STRIP);
                    for i in 0..=ns {
                        let (x, y) = (inner * f64::from(sin[i]), inner * f64::from(cos[i]));
                        self.v3(x as f32, y as f32, 0.0);
                    }
                    self.end();
                    return;
                }
                for j in 0..=loops {
                    circle(self, r_at(j));
                }
                for i in 0..slices2 {
                    spoke(self, i);
                }
            }
            DrawStyle::Silhouette => {
                if !full {
                    spoke(self, 0);
                    spoke(self, ns);
                }
                circle(self, r_at(0));
                if inner != outer {
                    circle(self, r_at(loops));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::consts as gl;

    #[test]
    fn bad_parameters_are_glu_errors_and_draw_nothing() {
        let mut c = Context::new(16, 16).unwrap();
        let mut q = Quadric::new();
        q.set_draw_style(12345);
        assert_eq!(q.take_error(), Some(GLU_INVALID_ENUM));
        assert_eq!(
            q.draw_style,
            DrawStyle::Fill,
            "a rejected style changes nothing"
        );
        q.set_normals(GLU_FILL);
        assert_eq!(q.take_error(), Some(GLU_INVALID_ENUM));
        q.set_orientation(0);
        assert_eq!(q.take_error(), Some(GLU_INVALID_ENUM));
        type Case<'a> = &'a dyn Fn(&mut Context, &mut Quadric);
        let cases: [Case; 7] = [
            &|c, q| c.glu_sphere(q, 1.0, 1, 5),
            &|c, q| c.glu_sphere(q, f64::NAN, 8, 5),
            &|c, q| c.glu_cylinder(q, -1.0, 1.0, 1.0, 8, 2),
            &|c, q| c.glu_cylinder(q, 0.0, 0.0, 0.0, 8, 2),
            &|c, q| c.glu_disk(q, 2.0, 1.0, 8, 2),
            &|c, q| c.glu_partial_disk(q, 0.0, 1.0, 8, 0, 0.0, 90.0),
            &|c, q| c.glu_partial_disk(q, 0.0, f64::INFINITY, 8, 2, 0.0, 90.0),
        ];
        for case in cases {
            case(&mut c, &mut q);
            assert_eq!(q.take_error(), Some(GLU_INVALID_VALUE));
        }
        assert!(c.framebuffer().color.pixels().iter().all(|p| p.r == 0));
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn huge_subdivisions_are_capped_and_shapes_cover_what_they_should() {
        let mut c = Context::new(32, 32).unwrap();
        c.matrix_mode(gl::PROJECTION);
        c.glu_ortho_2d(-2.0, 2.0, -2.0, 2.0);
        let mut q = Quadric::new();
        // Capped at 239 slices and stacks: bounded work.
        c.glu_sphere(&mut q, 1.0, i32::MAX, i32::MAX);
        c.glu_cylinder(&mut q, 1.0, 1.0, 1.0, i32::MAX, 2);
        assert_eq!(q.take_error(), None);
        // A unit disk from above covers about π/16 of the 4 × 4 window's pixels.
        c.clear(gl::COLOR_BUFFER_BIT);
        c.glu_disk(&mut q, 0.0, 1.0, 64, 1);
        let lit = c
            .framebuffer()
            .color
            .pixels()
            .iter()
            .filter(|p| p.r > 0)
            .count();
        let want = std::f64::consts::PI / 16.0 * 1024.0;
        assert!((lit as f64 - want).abs() < 8.0, "{lit} vs {want}");
        // A partial disk of a quarter turn covers a quarter of it.
        c.clear(gl::COLOR_BUFFER_BIT);
        c.glu_partial_disk(&mut q, 0.0, 1.0, 64, 1, 0.0, 90.0);
        let quarter = c
            .framebuffer()
            .color
            .pixels()
            .iter()
            .filter(|p| p.r > 0)
            .count();
        assert!((quarter as f64 - want / 4.0).abs() < 6.0, "{quarter}");
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }
}
