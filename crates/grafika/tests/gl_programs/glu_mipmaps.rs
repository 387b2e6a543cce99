//! GLU's mipmaps and image scaling (tests/c/gl_textures.c "tex_mipmaps", call for call):
//! gluBuild2DMipmaps of an image that is not a power of two, drawn trilinearly from 64 to 4
//! pixels; gluBuild2DMipmapLevels for some levels only; gluScaleImage up and down; and the
//! texture coordinates of gluQuadricTexture on cylinders and disks.

use super::textures::{checker, quad};
use super::*;

#[test]
fn glu_mipmaps_and_scaling_match_mesa() {
    run("tex_mipmaps", 240, 100, |c| {
        let mut img = vec![0u8; 40 * 24 * 3];
        for j in 0..24 {
            for i in 0..40 {
                let p = &mut img[3 * (j * 40 + i)..][..3];
                p[0] = if (i / 5) % 2 == 1 { 230 } else { 40 };
                p[1] = (j * 10) as u8;
                p[2] = ((i * 6 + j * 3) % 256) as u8;
            }
        }
        let small: Vec<u8> = (0..45).map(|i| ((i * 37 + 11) % 256) as u8).collect();
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 240.0, 0.0, 100.0, -1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.pixel_store(gl::PACK_ALIGNMENT, 1);
        let tex = c.gen_textures(2);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        let rgb = gl::RGB as i32;
        let r = c.glu_build_mipmaps(
            2,
            gl::TEXTURE_2D,
            rgb,
            [40, 24, 1],
            gl::RGB,
            gl::UNSIGNED_BYTE,
            &img,
            None,
        );
        assert_eq!(r, 0);
        let filter = |c: &mut Context, p: u32, v: u32| {
            c.tex_parameter(gl::TEXTURE_2D, p, [v as f32, 0.0, 0.0, 0.0])
        };
        filter(c, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR);
        filter(c, gl::TEXTURE_MAG_FILTER, gl::LINEAR);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        c.enable(gl::TEXTURE_2D);
        let mut x = 2.1;
        let mut size = 64.0;
        while size >= 4.0 {
            quad(c, x, 30.1, x + size, 30.1 + size, 0.0, 0.0, 1.0, 1.0);
            x += size + 4.0;
            size /= 2.0;
        }
        // Levels 1 to 3 only, of an 8 × 8 checkerboard given as level 1.
        c.bind_texture(gl::TEXTURE_2D, tex[1]);
        let level0 = checker(16, 0);
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            16,
            16,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&level0),
        );
        let level1 = checker(8, 2);
        let r = c.glu_build_mipmaps(
            2,
            gl::TEXTURE_2D,
            gl::RGBA as i32,
            [8, 8, 1],
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            &level1,
            Some((1, 1, 4)),
        );
        assert_eq!(r, 0);
        filter(c, gl::TEXTURE_MIN_FILTER, gl::NEAREST_MIPMAP_NEAREST);
        quad(c, 200.1, 70.1, 216.1, 86.1, 0.0, 0.0, 1.0, 1.0);
        quad(c, 220.1, 70.1, 228.1, 78.1, 0.0, 0.0, 1.0, 1.0);
        quad(c, 230.1, 70.1, 234.1, 74.1, 0.0, 0.0, 1.0, 1.0);
        c.disable(gl::TEXTURE_2D);
        // gluScaleImage up and down.
        let mut big = vec![0u8; 30 * 20 * 3];
        let r = c.glu_scale_image(
            gl::RGB,
            [5, 3],
            gl::UNSIGNED_BYTE,
            &small,
            [30, 20],
            gl::UNSIGNED_BYTE,
            &mut big,
        );
        assert_eq!(r, 0);
        c.raster_pos4(150.0, 2.0, 0.0, 1.0);
        c.draw_pixels(30, 20, gl::RGB, gl::UNSIGNED_BYTE, big);
        let mut tiny = vec![0u8; 6];
        c.glu_scale_image(
            gl::RGB,
            [5, 3],
            gl::UNSIGNED_BYTE,
            &small,
            [2, 1],
            gl::UNSIGNED_BYTE,
            &mut tiny,
        );
        c.raster_pos4(190.0, 2.0, 0.0, 1.0);
        c.pixel_zoom(10.0, 10.0);
        c.draw_pixels(2, 1, gl::RGB, gl::UNSIGNED_BYTE, tiny);
        c.pixel_zoom(1.0, 1.0);
    });
}

/// gluQuadricTexture on cylinders (outside and inside), a disk with a hole and a partial disk
/// (tests/c/gl_textures.c "tex_quadrics", call for call).
#[test]
fn textured_quadrics_match_mesa() {
    use grafika::gl::quadric::Quadric;
    run("tex_quadrics", 240, 100, |c| {
        let texels = checker(16, 4);
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        let tex = c.gen_textures(1)[0];
        c.bind_texture(gl::TEXTURE_2D, tex);
        for p in [gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER] {
            c.tex_parameter(gl::TEXTURE_2D, p, [gl::LINEAR as f32, 0.0, 0.0, 0.0]);
        }
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            16,
            16,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        );
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        c.enable(gl::TEXTURE_2D);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(40.0, 2.4, 1.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        let mut q = Quadric::default();
        q.set_texture(true);
        for k in 0..4 {
            c.load_identity();
            c.translate(-3.3 + 2.2 * f64::from(k), 0.0, -7.0);
            c.rotate(-60.0, 1.0, 0.0, 0.0);
            c.rotate(20.0, 0.0, 0.0, 1.0);
            match k {
                0 => {
                    c.translate(0.0, 0.0, -0.8);
                    c.glu_cylinder(&mut q, 0.8, 0.5, 1.6, 12, 3);
                }
                1 => {
                    q.inside = true;
                    c.translate(0.0, 0.0, -0.8);
                    c.glu_cylinder(&mut q, 0.9, 0.9, 1.6, 10, 2);
                    q.inside = false;
                }
                2 => c.glu_disk(&mut q, 0.3, 1.0, 16, 3),
                _ => {
                    c.glu_disk(&mut q, 0.0, 1.0, 12, 2);
                    c.translate(0.0, 0.0, 0.3);
                    c.glu_partial_disk(&mut q, 0.2, 0.7, 10, 2, 30.0, 200.0);
                }
            }
        }
        c.disable(gl::TEXTURE_2D);
    });
}
