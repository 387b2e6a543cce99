#!/usr/bin/env bash
# Regenerates this folder's references: tests/c/gl_exercises.c on OSMesa llvmpipe (committed)
# and softpipe (compared, to bound each tolerance). Needs libosmesa6-dev, libglu1-mesa-dev, gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cc -O1 -o "$tmp/ex" "$root/tests/c/gl_exercises.c" $(pkg-config --cflags --libs osmesa glu) -lGL -lm
GALLIUM_DRIVER=llvmpipe "$tmp/ex" "$tmp/llvmpipe"
GALLIUM_DRIVER=softpipe "$tmp/ex" "$tmp/softpipe"
for name in gouraud_triangle three_points polygon line midpoint_circle stippled_pentagon die lit_die rainbow animation; do
    python3 "$here/../raster/ppm_to_png.py" "$tmp/llvmpipe-$name.ppm" "$here/$name.png"
    python3 "$here/../raster/ppm_to_png.py" "$tmp/softpipe-$name.ppm" "$tmp/softpipe-$name.png"
    echo "$name: softpipe vs llvmpipe: $(python3 "$here/../compare_png.py" "$here/$name.png" "$tmp/softpipe-$name.png" 1)"
done
