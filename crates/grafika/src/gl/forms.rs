//! The typed forms of the vertex-attribute calls, as OpenGL names them: glVertex{2,3,4}{s,i,f,d}\[v\],
//! glColor{3,4}{b,s,i,f,d,ub,us,ui}\[v\], glNormal3{b,s,i,f,d}\[v\], glRasterPos{2,3,4}{s,i,f,d}\[v\]
//! and glRect{s,i,f,d}\[v\]. Each converts its arguments as OpenGL 1.5 §2.7 says and issues the
//! one op-table entry of its call (z = 0 and w = 1 filled in; colour alpha 1): integer colour
//! and normal components are normalized — unsigned c/(2ᵇ − 1), signed (2c + 1)/(2ᵇ − 1) (table
//! 2.9) — while integer vertices and raster positions are taken as they are.

use super::Context;

/// A component type of the typed GL calls.
pub trait Component: Copy {
    /// The value as a coordinate.
    fn coordinate(self) -> f64;
    /// The value as a colour or normal component (normalized for integer types).
    fn normalized(self) -> f64;
}

macro_rules! float_component {
    ($($t:ty),*) => {$(
        impl Component for $t {
            fn coordinate(self) -> f64 { f64::from(self) }
            fn normalized(self) -> f64 { f64::from(self) }
        }
    )*};
}
float_component!(f32, f64);

macro_rules! unsigned_component {
    ($($t:ty),*) => {$(
        impl Component for $t {
            fn coordinate(self) -> f64 { f64::from(self) }
            fn normalized(self) -> f64 { f64::from(self) / f64::from(<$t>::MAX) }
        }
    )*};
}
unsigned_component!(u8, u16, u32);

macro_rules! signed_component {
    ($($t:ty => $u:ty),*) => {$(
        impl Component for $t {
            fn coordinate(self) -> f64 { f64::from(self) }
            fn normalized(self) -> f64 { (2.0 * f64::from(self) + 1.0) / f64::from(<$u>::MAX) }
        }
    )*};
}
signed_component!(i8 => u8, i16 => u16, i32 => u32);

macro_rules! vertex_forms {
    ($t:ty, $v2:ident, $v2v:ident, $v3:ident, $v3v:ident, $v4:ident, $v4v:ident,
     $r2:ident, $r2v:ident, $r3:ident, $r3v:ident, $r4:ident, $r4v:ident, $rect:ident, $rectv:ident) => {
        impl Context {
            #[doc = concat!("gl", stringify!($v2), ": z = 0, w = 1.")]
            pub fn $v2(&mut self, x: $t, y: $t) {
                self.vertex4(x.coordinate(), y.coordinate(), 0.0, 1.0);
            }
            #[doc = concat!("gl", stringify!($v2v), ".")]
            pub fn $v2v(&mut self, v: &[$t; 2]) {
                self.$v2(v[0], v[1]);
            }
            #[doc = concat!("gl", stringify!($v3), ": w = 1.")]
            pub fn $v3(&mut self, x: $t, y: $t, z: $t) {
                self.vertex4(x.coordinate(), y.coordinate(), z.coordinate(), 1.0);
            }
            #[doc = concat!("gl", stringify!($v3v), ".")]
            pub fn $v3v(&mut self, v: &[$t; 3]) {
                self.$v3(v[0], v[1], v[2]);
            }
            #[doc = concat!("gl", stringify!($v4), ".")]
            pub fn $v4(&mut self, x: $t, y: $t, z: $t, w: $t) {
                self.vertex4(
                    x.coordinate(),
                    y.coordinate(),
                    z.coordinate(),
                    w.coordinate(),
                );
            }
            #[doc = concat!("gl", stringify!($v4v), ".")]
            pub fn $v4v(&mut self, v: &[$t; 4]) {
                self.$v4(v[0], v[1], v[2], v[3]);
            }
            #[doc = concat!("gl", stringify!($r2), ": z = 0, w = 1.")]
            pub fn $r2(&mut self, x: $t, y: $t) {
                self.raster_pos4(x.coordinate(), y.coordinate(), 0.0, 1.0);
            }
            #[doc = concat!("gl", stringify!($r2v), ".")]
            pub fn $r2v(&mut self, v: &[$t; 2]) {
                self.$r2(v[0], v[1]);
            }
            #[doc = concat!("gl", stringify!($r3), ": w = 1.")]
            pub fn $r3(&mut self, x: $t, y: $t, z: $t) {
                self.raster_pos4(x.coordinate(), y.coordinate(), z.coordinate(), 1.0);
            }
            #[doc = concat!("gl", stringify!($r3v), ".")]
            pub fn $r3v(&mut self, v: &[$t; 3]) {
                self.$r3(v[0], v[1], v[2]);
            }
            #[doc = concat!("gl", stringify!($r4), ".")]
            pub fn $r4(&mut self, x: $t, y: $t, z: $t, w: $t) {
                self.raster_pos4(
                    x.coordinate(),
                    y.coordinate(),
                    z.coordinate(),
                    w.coordinate(),
                );
            }
            #[doc = concat!("gl", stringify!($r4v), ".")]
            pub fn $r4v(&mut self, v: &[$t; 4]) {
                self.$r4(v[0], v[1], v[2], v[3]);
            }
            #[doc = concat!("gl", stringify!($rect), ".")]
            pub fn $rect(&mut self, x1: $t, y1: $t, x2: $t, y2: $t) {
                self.rect(
                    x1.coordinate(),
                    y1.coordinate(),
                    x2.coordinate(),
                    y2.coordinate(),
                );
            }
            #[doc = concat!("gl", stringify!($rectv), ": two corners.")]
            pub fn $rectv(&mut self, a: &[$t; 2], b: &[$t; 2]) {
                self.$rect(a[0], a[1], b[0], b[1]);
            }
        }
    };
}

vertex_forms!(
    i16,
    vertex2s,
    vertex2sv,
    vertex3s,
    vertex3sv,
    vertex4s,
    vertex4sv,
    raster_pos2s,
    raster_pos2sv,
    raster_pos3s,
    raster_pos3sv,
    raster_pos4s,
    raster_pos4sv,
    rects,
    rectsv
);
vertex_forms!(
    i32,
    vertex2i,
    vertex2iv,
    vertex3i,
    vertex3iv,
    vertex4i,
    vertex4iv,
    raster_pos2i,
    raster_pos2iv,
    raster_pos3i,
    raster_pos3iv,
    raster_pos4i,
    raster_pos4iv,
    recti,
    rectiv
);
vertex_forms!(
    f32,
    vertex2f,
    vertex2fv,
    vertex3f,
    vertex3fv,
    vertex4f,
    vertex4fv,
    raster_pos2f,
    raster_pos2fv,
    raster_pos3f,
    raster_pos3fv,
    raster_pos4f,
    raster_pos4fv,
    rectf,
    rectfv
);
vertex_forms!(
    f64,
    vertex2d,
    vertex2dv,
    vertex3d,
    vertex3dv,
    vertex4d,
    vertex4dv,
    raster_pos2d,
    raster_pos2dv,
    raster_pos3d,
    raster_pos3dv,
    raster_pos4d,
    raster_pos4dv,
    rectd,
    rectdv
);

macro_rules! color_forms {
    ($t:ty, $c3:ident, $c3v:ident, $c4:ident, $c4v:ident) => {
        impl Context {
            #[doc = concat!("gl", stringify!($c3), ": alpha 1.")]
            pub fn $c3(&mut self, r: $t, g: $t, b: $t) {
                let n = |v: $t| v.normalized() as f32;
                self.color4(n(r), n(g), n(b), 1.0);
            }
            #[doc = concat!("gl", stringify!($c3v), ".")]
            pub fn $c3v(&mut self, v: &[$t; 3]) {
                self.$c3(v[0], v[1], v[2]);
            }
            #[doc = concat!("gl", stringify!($c4), ".")]
            pub fn $c4(&mut self, r: $t, g: $t, b: $t, a: $t) {
                let n = |v: $t| v.normalized() as f32;
                self.color4(n(r), n(g), n(b), n(a));
            }
            #[doc = concat!("gl", stringify!($c4v), ".")]
            pub fn $c4v(&mut self, v: &[$t; 4]) {
                self.$c4(v[0], v[1], v[2], v[3]);
            }
        }
    };
}

color_forms!(i8, color3b, color3bv, color4b, color4bv);
color_forms!(i16, color3s, color3sv, color4s, color4sv);
color_forms!(i32, color3i, color3iv, color4i, color4iv);
color_forms!(f32, color3f, color3fv, color4f, color4fv);
color_forms!(f64, color3d, color3dv, color4d, color4dv);
color_forms!(u8, color3ub, color3ubv, color4ub, color4ubv);
color_forms!(u16, color3us, color3usv, color4us, color4usv);
color_forms!(u32, color3ui, color3uiv, color4ui, color4uiv);

macro_rules! normal_forms {
    ($t:ty, $n3:ident, $n3v:ident) => {
        impl Context {
            #[doc = concat!("gl", stringify!($n3), ".")]
            pub fn $n3(&mut self, x: $t, y: $t, z: $t) {
                self.normal3(x.normalized(), y.normalized(), z.normalized());
            }
            #[doc = concat!("gl", stringify!($n3v), ".")]
            pub fn $n3v(&mut self, v: &[$t; 3]) {
                self.$n3(v[0], v[1], v[2]);
            }
        }
    };
}

normal_forms!(i8, normal3b, normal3bv);
normal_forms!(i16, normal3s, normal3sv);
normal_forms!(i32, normal3i, normal3iv);
normal_forms!(f32, normal3f, normal3fv);
normal_forms!(f64, normal3d, normal3dv);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::consts as gl;

    #[test]
    fn typed_forms_convert_as_the_specification_says() {
        let mut c = Context::new(4, 4).unwrap();
        c.color3ub(255, 0, 51);
        assert_eq!(c.get_floatv(gl::CURRENT_COLOR), [1.0, 0.0, 0.2, 1.0]);
        c.color4b(127, -128, 0, 127);
        let col = c.get_doublev(gl::CURRENT_COLOR);
        assert_eq!(col[0], 1.0);
        assert_eq!(col[1], 0.0, "(2·(−128) + 1)/255 = −1, clamped to 0");
        assert!((col[2] - 1.0 / 255.0).abs() < 1e-7);
        c.color3us(65535, 0, 0);
        assert_eq!(c.get_floatv(gl::CURRENT_COLOR)[0], 1.0);
        c.color4ui(u32::MAX, 0, u32::MAX / 2, u32::MAX);
        assert!((c.get_doublev(gl::CURRENT_COLOR)[2] - 0.5).abs() < 1e-6);
        c.normal3b(127, 0, -128);
        assert_eq!(c.get_doublev(gl::CURRENT_NORMAL), [1.0, 1.0 / 255.0, -1.0]);
        c.normal3fv(&[0.0, 0.5, 0.25]);
        assert_eq!(c.get_doublev(gl::CURRENT_NORMAL), [0.0, 0.5, 0.25]);
        // Integer vertices are coordinates as they are: glVertex2i(1, 1) under the default
        // projection is outside; glRecti(−1, −1, 1, 1) fills the window.
        c.color3f(1.0, 1.0, 1.0);
        c.recti(-1, -1, 1, 1);
        assert!(c.framebuffer().color.pixels().iter().all(|p| p.r == 255));
        c.raster_pos2i(0, 0);
        assert_eq!(
            c.get_doublev(gl::CURRENT_RASTER_POSITION),
            [2.0, 2.0, 0.5, 1.0]
        );
        c.raster_pos3dv(&[-1.0, -1.0, -1.0]);
        assert_eq!(
            c.get_doublev(gl::CURRENT_RASTER_POSITION),
            [0.0, 0.0, 0.0, 1.0]
        );
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }
}
