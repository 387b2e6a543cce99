#!/usr/bin/env bash
# Regenerates glut_freeglut.txt: the transcript tests/c/glut_freeglut.c prints (freeglut's
# extensions: callback order, Ucall user data, glutMainLoopEvent, the end of glutMainLoop, window
# and menu data, device and layer queries) when built against Debian's freeglut and run on Mesa
# under Xvfb. Needs freeglut3-dev, xvfb, gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cc -O1 -o "$tmp/glut_freeglut" "$here/../c/glut_freeglut.c" -lglut -lGL
GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 640x480x24" \
    "$tmp/glut_freeglut" > "$here/glut_freeglut.txt"
echo "wrote $here/glut_freeglut.txt ($(wc -l < "$here/glut_freeglut.txt") lines)"
