#!/usr/bin/env bash
# Lists the OpenGL 1.0–1.3 core functions (from Debian's GL/gl.h, up to its GL_ARB_multitexture
# section), the GLU functions of Debian's libGLU.so.1 and the freeglut functions of Debian's
# libglut.so.3 that grafika's C library does not export yet — issue 17's gap, one name per line
# under a heading per library. Needs libgl-dev, libglu1-mesa-dev, freeglut3-dev and a built
# target/release/libgrafika_capi.so (cargo build --release -p grafika-capi).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
ours="$(mktemp)"
trap 'rm -f "$ours"' EXIT
nm -D --defined-only "$root/target/release/libgrafika_capi.so" | awk '{print $3}' | sort -u > "$ours"
lib=/usr/lib/x86_64-linux-gnu
echo "# OpenGL 1.0-1.3 core (GL/gl.h)"
awk '/GL_ARB_multitexture/ {exit} /GLAPI.*GLAPIENTRY gl[A-Z]/ {match($0, /gl[A-Z][A-Za-z0-9]*/); print substr($0, RSTART, RLENGTH)}' \
    /usr/include/GL/gl.h | sort -u | comm -23 - "$ours"
echo "# GLU ($lib/libGLU.so.1)"
nm -D --defined-only "$lib/libGLU.so.1" | awk '{print $3}' | grep -E '^glu[A-Z]' | sort -u | comm -23 - "$ours"
echo "# freeglut ($(readlink -f "$lib/libglut.so"))"
nm -D --defined-only "$lib/libglut.so" | awk '{print $3}' | grep -E '^glut[A-Z]' | sort -u | comm -23 - "$ours"
