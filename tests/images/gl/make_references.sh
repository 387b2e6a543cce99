#!/usr/bin/env bash
# Regenerates this folder's references: tests/c/gl_exercises.c (the course's exercises) and
# tests/c/gl_programs.c (small programs covering the GL interface) on OSMesa llvmpipe
# (committed) and softpipe (compared, to bound each tolerance), tests/c/gl_textures.c
# (texturing), tests/c/gl_transfer.c (feedback, pixel transfer) and tests/c/glu_programs.c
# (GLU's tessellator and NURBS renderer) the same way, and tests/c/glut_programs.c
# (freeglut's objects) through freeglut and Mesa's GLX under Xvfb. Needs libosmesa6-dev,
# libglu1-mesa-dev, freeglut3-dev, xvfb, gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
exercises="gouraud_triangle three_points polygon line midpoint_circle stippled_pentagon die lit_die rainbow animation projected_shadow shadow_volume"
transfer="feedback pixel_transfer"
glu="tess_star nurbs_surface nurbs_sheet nurbs_curves"
textures="tex_filters tex_wrap tex_env tex_gen tex_units tex_copy tex_combine tex_cube tex_mipmaps tex_quadrics separate_specular tex_lines"
programs="modes polygon_modes depth_funcs sizes matrix_stack projections display_lists vertex_arrays blending two_sided pixels pixel_formats read_formats alpha_test copy_pixels fog clip_planes stencil accum depth_of_field polygon_offset quadrics edge_flags color_material fragment_ops quad_lists attrib_stack client_arrays evaluators selection"
for src in gl_exercises gl_programs gl_textures gl_transfer glu_programs; do
    cc -O1 -o "$tmp/$src" "$root/tests/c/$src.c" $(pkg-config --cflags --libs osmesa glu) -lGL -lm
    GALLIUM_DRIVER=llvmpipe "$tmp/$src" "$tmp/llvmpipe"
    # softpipe (Mesa 22.3.6) crashes in gl_transfer's feedback mode and hangs in its pixel
    # transfer: it is not run on it.
    [ "$src" = gl_transfer ] && continue
    GALLIUM_DRIVER=softpipe "$tmp/$src" "$tmp/softpipe"
done
glut="glut_solids glut_wires lighting glut_teapot glut_teaset teapot_sphere_map bitmap_text stroke_text"
cc -O1 -o "$tmp/glut_programs" "$root/tests/c/glut_programs.c" -lglut -lGLU -lGL -lm
for driver in llvmpipe softpipe; do
    GALLIUM_DRIVER=$driver LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 640x480x24" \
        "$tmp/glut_programs" "$tmp/$driver"
done
# Selection's hit records, printed by gl_programs (compared as text, depths within 512).
cp "$tmp/llvmpipe-selection.txt" "$here/selection.txt"
echo "selection records: softpipe vs llvmpipe: $(cmp -s "$tmp/llvmpipe-selection.txt" "$tmp/softpipe-selection.txt" && echo identical || echo differ)"
# Feedback's buffer, printed by gl_transfer (compared as text, numbers within 0.002). softpipe
# (Mesa 22.3.6) crashes in feedback mode: only llvmpipe's is taken.
cp "$tmp/llvmpipe-feedback.txt" "$here/feedback.txt"
# The pixel maps gl_transfer reads back (compared as text). softpipe hangs on gl_transfer.
cp "$tmp/llvmpipe-pixel_transfer.txt" "$here/pixel_transfer.txt"
for name in $exercises $programs $textures $transfer $glu $glut; do
    python3 "$here/../raster/ppm_to_png.py" "$tmp/llvmpipe-$name.ppm" "$here/$name.png"
    [ -f "$tmp/softpipe-$name.ppm" ] || continue
    python3 "$here/../raster/ppm_to_png.py" "$tmp/softpipe-$name.ppm" "$tmp/softpipe-$name.png"
    echo "$name: softpipe vs llvmpipe: $(python3 "$here/../compare_png.py" "$here/$name.png" "$tmp/softpipe-$name.png" 1)"
done
# The course's exercises as GLUT programs (tests/c/exercises/, the C conformance suite's) on Mesa
# and freeglut under Xvfb, captured at their frame by the preloaded tests/c/exercises/
# mesa_capture.c: each must equal the OSMesa picture of gl_exercises.c committed above, which
# is the reference both are compared with.
cc -shared -fPIC -o "$tmp/mesa_capture.so" "$root/tests/c/exercises/mesa_capture.c" -ldl -lGL -lglut
for name in $exercises; do
    frame=1; [ "$name" = animation ] && frame=10
    cc -O1 -o "$tmp/ex_$name" "$root/tests/c/exercises/$name.c" -lglut -lGLU -lGL -lm
    LD_PRELOAD="$tmp/mesa_capture.so" CAPTURE_OUTPUT="$tmp/glut-$name.ppm" CAPTURE_FRAME=$frame \
        GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 640x480x24" \
        "$tmp/ex_$name"
    python3 "$here/../raster/ppm_to_png.py" "$tmp/glut-$name.ppm" "$tmp/glut-$name.png"
    echo "$name: GLUT program on Mesa vs the committed reference: $(python3 "$here/../compare_png.py" "$here/$name.png" "$tmp/glut-$name.png" 0)"
done
