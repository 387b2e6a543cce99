//! Texturing through the GL layer: the errors of bad images and parameters, incomplete
//! textures, the attribute stack's texture group, display lists and arrays carrying texture
//! coordinates.

use super::*;

/// The colour of pixel (x, y) as RGB.
fn rgb(c: &Context, x: i32, y: i32) -> [u8; 3] {
    let p = c.picture().get(x, y).unwrap();
    [p.r, p.g, p.b]
}

/// A 2 × 2 RGB texture: red, green / blue, white.
const TEXELS: [u8; 12] = [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255];

fn image(c: &mut Context, w: i32, h: i32, data: Option<&[u8]>) {
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGB as i32,
        w,
        h,
        0,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        data,
    );
}

/// A 32 × 32 window-filling quad with texture coordinates from (0, 0) to (1, 1).
fn fill(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.ortho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
    c.begin(gl::QUADS);
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        c.tex_coord2(s, t);
        c.vertex2(f64::from(s) * 32.0, f64::from(t) * 32.0);
    }
    c.end();
}

#[test]
fn bad_images_set_the_specified_errors_and_change_nothing() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    image(&mut c, 2, 2, Some(&TEXELS));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // Not a power of two, a negative size, beyond the maximum, a bad level or border.
    image(&mut c, 3, 2, Some(&[0; 18]));
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    image(&mut c, -2, 2, None);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    image(&mut c, 1 << 20, 1, None);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    for level in [-1, 12] {
        c.tex_image_2d(
            gl::TEXTURE_2D,
            level,
            3,
            2,
            2,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            None,
        );
        assert_eq!(c.get_error(), gl::INVALID_VALUE, "level {level}");
    }
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        3,
        2,
        2,
        2,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    // Wrong enums: the target, the internal format, the format, the type.
    c.tex_image_2d(
        gl::TEXTURE_1D,
        0,
        3,
        2,
        2,
        0,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        7,
        2,
        2,
        0,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        3,
        2,
        2,
        0,
        gl::DEPTH_COMPONENT,
        gl::FLOAT,
        None,
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_image_2d(gl::TEXTURE_2D, 0, 3, 2, 2, 0, gl::RGB, 0x1234, None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Too little data.
    image(&mut c, 2, 2, Some(&TEXELS[..5]));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // Nothing changed: still the first image.
    assert_eq!(
        c.get_tex_level_parameteriv(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH),
        [2]
    );
    // A null image allocates the level.
    image(&mut c, 8, 4, None);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(
        c.get_tex_level_parameteriv(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH),
        [8]
    );
    assert_eq!(
        c.get_tex_level_parameteriv(gl::TEXTURE_2D, 0, gl::TEXTURE_HEIGHT),
        [4]
    );
    // Sub-images: outside the level, or of a level not specified.
    c.tex_sub_image_2d(
        gl::TEXTURE_2D,
        0,
        [7, 0],
        [2, 2],
        gl::RGB,
        gl::UNSIGNED_BYTE,
        &TEXELS,
    );
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_sub_image_2d(
        gl::TEXTURE_2D,
        3,
        [0, 0],
        [1, 1],
        gl::RGB,
        gl::UNSIGNED_BYTE,
        &TEXELS,
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // A proxy answers the size query without an error, zeros for a size it cannot take.
    c.tex_image_2d(
        gl::PROXY_TEXTURE_2D,
        0,
        4,
        64,
        64,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert_eq!(
        c.get_tex_level_parameteriv(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH),
        [64]
    );
    c.tex_image_2d(
        gl::PROXY_TEXTURE_2D,
        0,
        4,
        1 << 14,
        64,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(
        c.get_tex_level_parameteriv(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH),
        [0]
    );
}

#[test]
fn bad_parameters_and_objects_set_errors() {
    let mut c = ctx();
    let names = c.gen_textures(2);
    assert_eq!(names.len(), 2);
    assert!(!c.is_texture(names[0]), "a name is a texture once bound");
    c.bind_texture(gl::TEXTURE_2D, names[0]);
    assert!(c.is_texture(names[0]));
    c.bind_texture(gl::TEXTURE_1D, names[0]);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.bind_texture(gl::TEXTURE_2D, 0x1234_5678);
    assert_eq!(c.get_error(), gl::NO_ERROR, "binding a new name makes it");
    assert_eq!(c.get_integerv(gl::TEXTURE_BINDING_2D), [0x1234_5678]);
    c.tex_parameteri(
        gl::TEXTURE_2D,
        gl::TEXTURE_MAG_FILTER,
        gl::LINEAR_MIPMAP_LINEAR as i32,
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::LINEAR as i32);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, [f32::NAN; 4]);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, -1);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::LINEAR as i32);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_gen(
        gl::R,
        gl::TEXTURE_GEN_MODE,
        [f64::from(gl::SPHERE_MAP), 0.0, 0.0, 0.0],
    );
    assert_eq!(
        c.get_error(),
        gl::INVALID_ENUM,
        "sphere maps make s and t only"
    );
    c.active_texture(gl::TEXTURE0 + 4);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.multi_tex_coord4(gl::TEXTURE0 + 9, 1.0, 2.0, 3.0, 4.0);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(
        c.get_tex_parameterfv(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER),
        [gl::NEAREST_MIPMAP_LINEAR as f32]
    );
    // Deleting the bound texture binds the default one.
    c.delete_textures(&[0x1234_5678]);
    assert_eq!(c.get_integerv(gl::TEXTURE_BINDING_2D), [0]);
    assert!(!c.is_texture(0x1234_5678));
    assert!(!c.are_textures_resident(&[names[1]]));
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
}

#[test]
fn an_incomplete_texture_draws_as_if_texturing_were_off() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    image(&mut c, 2, 2, Some(&TEXELS));
    c.enable(gl::TEXTURE_2D);
    c.color3(0.5, 0.5, 0.5);
    // The initial minification filter needs mipmaps, which are missing.
    fill(&mut c);
    assert_eq!(rgb(&c, 4, 4), [128, 128, 128]);
    // Complete without mipmaps: the quad is magnified by 16, nearest, modulating grey.
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    fill(&mut c);
    assert_eq!(rgb(&c, 4, 4), [128, 0, 0]);
    assert_eq!(rgb(&c, 28, 4), [0, 128, 0]);
    assert_eq!(rgb(&c, 4, 28), [0, 0, 128]);
    assert_eq!(rgb(&c, 28, 28), [128, 128, 128]);
    // REPLACE ignores the fragment's colour.
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    fill(&mut c);
    assert_eq!(rgb(&c, 4, 4), [255, 0, 0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn the_texture_group_pushes_and_pops() {
    let mut c = ctx();
    let t = c.gen_textures(1)[0];
    c.bind_texture(gl::TEXTURE_2D, t);
    c.enable(gl::TEXTURE_2D);
    c.tex_coord4(0.1, 0.2, 0.3, 0.4);
    c.push_attrib(gl::TEXTURE_BIT | gl::CURRENT_BIT);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::DECAL as i32);
    c.bind_texture(gl::TEXTURE_2D, 0);
    c.disable(gl::TEXTURE_2D);
    c.tex_coord2(5.0, 6.0);
    c.active_texture(gl::TEXTURE2);
    c.pop_attrib();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_integerv(gl::ACTIVE_TEXTURE), [gl::TEXTURE0 as i32]);
    assert_eq!(c.get_integerv(gl::TEXTURE_BINDING_2D), [t as i32]);
    assert!(c.is_enabled(gl::TEXTURE_2D));
    assert_eq!(
        c.get_tex_envfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE),
        [gl::MODULATE as f32]
    );
    assert_eq!(
        c.get_tex_parameterfv(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER),
        [gl::NEAREST_MIPMAP_LINEAR as f32]
    );
    assert_eq!(
        c.get_floatv(gl::CURRENT_TEXTURE_COORDS),
        [0.1, 0.2, 0.3, 0.4]
    );
}

#[test]
fn lists_and_arrays_carry_texture_coordinates() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    image(&mut c, 2, 2, Some(&TEXELS));
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    c.enable(gl::TEXTURE_2D);
    c.matrix_mode(gl::PROJECTION);
    c.ortho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
    // A folded list primitive without glTexCoord takes the current coordinates when called.
    let list = c.gen_lists(1);
    c.new_list(list, gl::COMPILE);
    c.rect(0.0, 0.0, 32.0, 32.0);
    c.begin(gl::TRIANGLES);
    c.vertex2(0.0, 0.0);
    c.vertex2(32.0, 0.0);
    c.vertex2(0.0, 32.0);
    c.end();
    c.end_list();
    c.tex_coord2(0.75, 0.75);
    c.call_list(list);
    assert_eq!(rgb(&c, 4, 4), [255, 255, 255]);
    c.tex_coord2(0.25, 0.75);
    c.call_list(list);
    assert_eq!(rgb(&c, 4, 4), [0, 0, 255]);
    // A texture coordinate array (GL_FLOAT, 2 per element).
    let coords: [f32; 6] = [0.75, 0.25, 0.75, 0.25, 0.75, 0.25];
    let verts: [f32; 6] = [0.0, 0.0, 32.0, 0.0, 0.0, 32.0];
    let arrays = crate::gl::arrays::ClientArrays {
        vertex: Some(crate::gl::arrays::ClientArray {
            size: 2,
            stride: 0,
            data: crate::gl::arrays::ArrayData::F32(&verts),
        }),
        tex_coords: [
            Some(crate::gl::arrays::ClientArray {
                size: 2,
                stride: 0,
                data: crate::gl::arrays::ArrayData::F32(&coords),
            }),
            None,
            None,
            None,
        ],
        ..Default::default()
    };
    c.draw_arrays_from(gl::TRIANGLES, 0, 3, &arrays);
    assert_eq!(rgb(&c, 4, 4), [0, 255, 0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn get_tex_image_reads_levels_back() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    c.pixel_store(gl::PACK_ALIGNMENT, 1);
    image(&mut c, 2, 2, Some(&TEXELS));
    let n = c
        .tex_image_bytes(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(n, 16);
    let mut out = vec![7u8; n];
    assert!(c.get_tex_image_into(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out));
    assert_eq!(
        out,
        [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255]
    );
    // Read as luminance, an RGBA texture gives its red (not R + G + B as glReadPixels;
    // piglit's getteximage-luminance).
    let mut lum = [7u8; 4];
    assert!(c.get_tex_image_into(
        gl::TEXTURE_2D,
        0,
        gl::LUMINANCE,
        gl::UNSIGNED_BYTE,
        &mut lum
    ));
    assert_eq!(lum, [255, 0, 0, 255]);
    // A luminance-alpha texture reads back as (L, 0, 0, A) (table 6.1).
    c.tex_image_2d(
        gl::TEXTURE_2D,
        1,
        gl::LUMINANCE_ALPHA as i32,
        1,
        1,
        0,
        gl::LUMINANCE_ALPHA,
        gl::UNSIGNED_BYTE,
        Some(&[200, 50]),
    );
    let mut out = [0u8; 4];
    assert!(c.get_tex_image_into(gl::TEXTURE_2D, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out));
    assert_eq!(out, [200, 0, 0, 50]);
    // A level not specified writes nothing; bad arguments set errors.
    let mut untouched = [9u8; 4];
    assert!(c.get_tex_image_into(
        gl::TEXTURE_2D,
        5,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &mut untouched
    ));
    assert_eq!(untouched, [9; 4]);
    assert!(!c.get_tex_image_into(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, &mut out));
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert!(!c.get_tex_image_into(gl::TEXTURE_2D, 99, gl::RGBA, gl::UNSIGNED_BYTE, &mut out));
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    assert!(!c.get_tex_image_into(0, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out));
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
}

#[test]
fn combine_and_cube_map_state_is_checked_and_reads_back() {
    let mut c = ctx();
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::COMBINE_RGB, gl::DOT3_RGBA as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::SOURCE2_ALPHA, gl::PRIMARY_COLOR as i32);
    c.tex_envi(
        gl::TEXTURE_ENV,
        gl::OPERAND1_RGB,
        gl::ONE_MINUS_SRC_ALPHA as i32,
    );
    c.tex_env(gl::TEXTURE_ENV, gl::RGB_SCALE, [4.0; 4]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let env = |c: &mut Context, p: u32| c.get_tex_envfv(gl::TEXTURE_ENV, p)[0] as u32;
    assert_eq!(env(&mut c, gl::TEXTURE_ENV_MODE), gl::COMBINE);
    assert_eq!(env(&mut c, gl::COMBINE_RGB), gl::DOT3_RGBA);
    assert_eq!(env(&mut c, gl::COMBINE_ALPHA), gl::MODULATE);
    assert_eq!(env(&mut c, gl::SOURCE2_ALPHA), gl::PRIMARY_COLOR);
    assert_eq!(env(&mut c, gl::SOURCE0_RGB), gl::TEXTURE);
    assert_eq!(env(&mut c, gl::OPERAND1_RGB), gl::ONE_MINUS_SRC_ALPHA);
    assert_eq!(env(&mut c, gl::OPERAND2_RGB), gl::SRC_ALPHA);
    assert_eq!(env(&mut c, gl::RGB_SCALE), 4);
    // DOT3 is a colour function only; alpha operands take no colour; scales are 1, 2, 4.
    c.tex_envi(gl::TEXTURE_ENV, gl::COMBINE_ALPHA, gl::DOT3_RGB as i32);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_envi(gl::TEXTURE_ENV, gl::OPERAND0_ALPHA, gl::SRC_COLOR as i32);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_env(gl::TEXTURE_ENV, gl::ALPHA_SCALE, [3.0; 4]);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_envi(gl::TEXTURE_ENV, gl::SOURCE1_RGB, gl::TEXTURE0 as i32);
    assert_eq!(
        c.get_error(),
        gl::INVALID_ENUM,
        "the crossbar is OpenGL 1.4"
    );
    // Cube maps: square faces through the face targets only.
    let t = c.gen_textures(1)[0];
    c.bind_texture(gl::TEXTURE_CUBE_MAP, t);
    assert_eq!(c.get_integerv(gl::TEXTURE_BINDING_CUBE_MAP), [t as i32]);
    let face = gl::TEXTURE_CUBE_MAP_POSITIVE_X + 3;
    c.tex_image_2d(face, 0, 3, 8, 4, 0, gl::RGB, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_image_2d(
        gl::TEXTURE_CUBE_MAP,
        0,
        3,
        8,
        8,
        0,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.tex_image_2d(face, 0, 3, 8, 8, 0, gl::RGB, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_tex_level_parameteriv(face, 0, gl::TEXTURE_WIDTH), [8]);
    assert_eq!(
        c.get_tex_level_parameteriv(face - 1, 0, gl::TEXTURE_WIDTH),
        [0]
    );
    c.enable(gl::TEXTURE_CUBE_MAP);
    assert!(c.is_enabled(gl::TEXTURE_CUBE_MAP));
    // Five faces missing: incomplete, so drawing is untextured.
    c.color3(0.5, 0.25, 1.0);
    fill(&mut c);
    assert_eq!(rgb(&c, 16, 16), [128, 64, 255]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn cube_faces_follow_the_major_axis() {
    use crate::texture::cube_face;
    // Table 3.19: the face and (s, t) of a direction.
    assert_eq!(cube_face([1.0, 0.0, 0.0]), (0, [0.5, 0.5]));
    assert_eq!(cube_face([-2.0, 1.0, 1.0]), (1, [0.75, 0.25]));
    assert_eq!(cube_face([0.5, 1.0, -0.5]), (2, [0.75, 0.25]));
    assert_eq!(cube_face([0.5, -1.0, -0.5]), (3, [0.75, 0.75]));
    assert_eq!(cube_face([0.5, 0.5, 1.0]), (4, [0.75, 0.25]));
    assert_eq!(cube_face([0.5, 0.5, -1.0]), (5, [0.25, 0.25]));
    // Ties go to x, then y; a zero or non-finite direction samples the middle of +X.
    assert_eq!(cube_face([1.0, 1.0, 1.0]).0, 0);
    assert_eq!(cube_face([0.0, 1.0, 1.0]).0, 2);
    assert_eq!(cube_face([0.0; 3]), (0, [0.5, 0.5]));
    assert_eq!(cube_face([f32::NAN, 0.0, 0.0]), (0, [0.5, 0.5]));
}

#[test]
fn the_strings_name_version_1_3_and_the_texturing_extensions() {
    let mut c = ctx();
    assert_eq!(c.get_string(gl::VERSION), Some("1.3 grafika"));
    let ext = c.get_string(gl::EXTENSIONS).unwrap();
    for e in [
        "GL_ARB_multitexture",
        "GL_ARB_texture_cube_map",
        "GL_ARB_texture_env_combine",
    ] {
        assert!(ext.split(' ').any(|x| x == e), "{e} in {ext:?}");
    }
    assert!(ext.split(' ').all(|x| x.starts_with("GL_")), "{ext:?}");
}

#[test]
fn huge_copies_are_refused_before_the_framebuffer_is_read() {
    let mut c = ctx();
    c.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 0, 0, i32::MAX, 4, 0);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 0, 0, 16, 16, 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 0, 0, 1 << 30, 1 << 30);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 8, 8, 0, 0, 16, 16);
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "outside the level");
    c.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 8, 8, 0, 0, 8, 8);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// A level-l image is at most GL_MAX_TEXTURE_SIZE / 2^l on a side (piglit's
/// max-texture-size-level).
#[test]
fn each_level_halves_the_largest_side() {
    let mut c = ctx();
    let max = c.get_integerv(gl::MAX_TEXTURE_SIZE)[0];
    for (level, w, h, want) in [
        (0, max, 1, gl::NO_ERROR),
        (0, 1, max, gl::NO_ERROR),
        (1, max, 1, gl::INVALID_VALUE),
        (1, max / 2, 1, gl::NO_ERROR),
        (2, 1, max / 2, gl::INVALID_VALUE),
        (11, 1, 1, gl::NO_ERROR),
    ] {
        c.tex_image_2d(
            gl::TEXTURE_2D,
            level,
            4,
            w,
            h,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            None,
        );
        assert_eq!(c.get_error(), want, "level {level}, {w} × {h}");
    }
}

/// A proxy answers bad arguments with the error and keeps its image; only a size the GL
/// cannot have empties it (piglit's proxy-texture).
#[test]
fn proxies_keep_their_image_on_errors() {
    let mut c = ctx();
    let proxy_width = |c: &mut Context| {
        c.get_tex_level_parameteriv(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH)[0]
    };
    let proxy = |c: &mut Context, level: i32, w: i32, border: i32, format: u32, kind: u32| {
        c.tex_image_2d(
            gl::PROXY_TEXTURE_2D,
            level,
            4,
            w,
            8,
            border,
            format,
            kind,
            None,
        );
        c.get_error()
    };
    assert_eq!(proxy(&mut c, 0, 8, 0, gl::RGBA, gl::FLOAT), gl::NO_ERROR);
    assert_eq!(proxy_width(&mut c), 8);
    for (level, w, border, format, kind, want) in [
        (5555, 8, 0, gl::RGBA, gl::FLOAT, gl::INVALID_VALUE),
        (0, -8, 0, gl::RGBA, gl::FLOAT, gl::INVALID_VALUE),
        (0, 8, 2, gl::RGBA, gl::FLOAT, gl::INVALID_VALUE),
        (
            0,
            8,
            0,
            gl::DEPTH_COMPONENT,
            gl::UNSIGNED_INT_8_8_8_8,
            gl::INVALID_OPERATION,
        ),
    ] {
        assert_eq!(proxy(&mut c, level, w, border, format, kind), want);
        assert_eq!(
            proxy_width(&mut c),
            8,
            "level {level}, width {w}, border {border}"
        );
    }
    assert_eq!(
        proxy(&mut c, 0, 1 << 20, 0, gl::RGBA, gl::FLOAT),
        gl::NO_ERROR
    );
    assert_eq!(proxy_width(&mut c), 0, "too large: emptied");
}

/// glTexSubImage without pixels (a C null pointer) is checked as the call and writes nothing;
/// a level never specified is GL_INVALID_OPERATION (piglit's teximage-errors).
#[test]
fn sub_images_without_pixels_are_only_checked() {
    let mut c = ctx();
    c.tex_image_2d(gl::TEXTURE_2D, 0, 4, 16, 16, 0, gl::RGBA, gl::FLOAT, None);
    let sub = |c: &mut Context, level: i32, at: i32, n: i32| {
        c.tex_sub_image_2d_call(TexSubImage {
            target: gl::TEXTURE_2D,
            level,
            offset: [at, at, 0],
            size: [n, n, 1],
            format: gl::RGBA,
            kind: gl::FLOAT,
            data: Vec::new(),
        });
        c.get_error()
    };
    assert_eq!(sub(&mut c, 0, 0, 8), gl::NO_ERROR);
    assert_eq!(sub(&mut c, 0, 6, 100), gl::INVALID_VALUE);
    assert_eq!(
        sub(&mut c, 1, 0, 8),
        gl::INVALID_OPERATION,
        "level 1 was never specified"
    );
}

/// glDrawPixels' and glBitmap's fragments are textured with the raster position's
/// coordinates (piglit's draw-pixel-with-texture): a red texture modulating the image.
#[test]
fn pixel_rectangles_and_bitmaps_are_textured() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    let red: Vec<u8> = [1.0f32, 0.0, 0.0, 1.0]
        .repeat(4)
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        4,
        2,
        2,
        0,
        gl::RGBA,
        gl::FLOAT,
        Some(&red),
    );
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    c.enable(gl::TEXTURE_2D);
    c.window_pos3(0.0, 0.0, 0.0);
    c.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, vec![51, 255, 0, 255]);
    assert_eq!(
        c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE),
        Some(vec![51, 0, 0, 255])
    );
    c.color3(0.0, 1.0, 1.0);
    c.window_pos3(2.0, 0.0, 0.0);
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, vec![0x80]);
    assert_eq!(
        c.read_pixels(2, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE),
        Some(vec![0, 0, 0, 255]),
        "cyan modulated by red"
    );
}
