#!/usr/bin/env bash
# Regenerates glut_bitmap_metrics.txt: freeglut's glutBitmapHeight, glutBitmapWidth (codes
# 1-255) and glutBitmapLength for each GLUT bitmap font, from tests/c/glut_metrics.c built
# against Debian's freeglut and run under Xvfb. Needs freeglut3-dev, xvfb, gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cc -O1 -o "$tmp/glut_metrics" "$here/../c/glut_metrics.c" -lglut -lGL
xvfb-run -a "$tmp/glut_metrics" > "$here/glut_bitmap_metrics.txt"
echo "wrote $here/glut_bitmap_metrics.txt ($(wc -l < "$here/glut_bitmap_metrics.txt") lines)"
