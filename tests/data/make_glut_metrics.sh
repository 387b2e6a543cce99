#!/usr/bin/env bash
# Regenerates glut_font_metrics.txt: freeglut's glutBitmapHeight, glutBitmapWidth (codes
# 1-255), glutBitmapLength, and the stroke fonts' height, widths and lengths, from tests/c/glut_metrics.c built
# against Debian's freeglut and run under Xvfb. Needs freeglut3-dev, xvfb, gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cc -O1 -o "$tmp/glut_metrics" "$here/../c/glut_metrics.c" -lglut -lGL
xvfb-run -a "$tmp/glut_metrics" > "$here/glut_font_metrics.txt"
echo "wrote $here/glut_font_metrics.txt ($(wc -l < "$here/glut_font_metrics.txt") lines)"
