#!/usr/bin/env bash
# Regenerates this folder's Mesa references: tests/c/lit_scenes.c rendered by OSMesa with
# llvmpipe (the committed PNGs) and softpipe (to measure how far Mesa's own rasterizers
# disagree, which bounds each image's tolerance). Needs libosmesa6-dev, libglu1-mesa-dev, gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cc -O1 -o "$tmp/lit" "$root/tests/c/lit_scenes.c" $(pkg-config --cflags --libs osmesa glu) -lGL -lm
GALLIUM_DRIVER=llvmpipe "$tmp/lit" "$tmp/llvmpipe"
GALLIUM_DRIVER=softpipe "$tmp/lit" "$tmp/softpipe"
for scene in gouraud flat spot; do
    python3 "$here/../raster/ppm_to_png.py" "$tmp/llvmpipe-$scene.ppm" "$here/$scene.png"
    python3 "$here/../raster/ppm_to_png.py" "$tmp/softpipe-$scene.ppm" "$tmp/softpipe-$scene.png"
    echo "$scene: softpipe vs llvmpipe: $(python3 "$here/../compare_png.py" "$here/$scene.png" "$tmp/softpipe-$scene.png" 2)"
done
