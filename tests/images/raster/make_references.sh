#!/usr/bin/env bash
# Regenerates the Mesa reference images of this folder. Needs Debian's libosmesa6-dev and gcc.
#   stipple.png — tests/c/stipple.c rendered by OSMesa (line and polygon stipples)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if ! pkg-config --exists osmesa 2>/dev/null; then
    echo "make_references.sh: needs OSMesa: apt-get install libosmesa6-dev" >&2
    exit 1
fi
cc -O1 -o "$tmp/stipple" "$root/tests/c/stipple.c" $(pkg-config --cflags --libs osmesa) -lGL
"$tmp/stipple" "$tmp/stipple.ppm"
python3 "$here/ppm_to_png.py" "$tmp/stipple.ppm" "$here/stipple.png"
echo "wrote $here/stipple.png ($(pkg-config --modversion osmesa) OSMesa)"
