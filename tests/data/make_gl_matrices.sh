#!/usr/bin/env bash
# Regenerates gl_matrices.txt: tests/c/matrices.c run on Mesa (OSMesa + GLU).
# Needs Debian's libosmesa6-dev, libglu1-mesa-dev and gcc.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for pc in osmesa glu; do
    pkg-config --exists "$pc" || { echo "make_gl_matrices.sh: needs $pc (apt-get install libosmesa6-dev libglu1-mesa-dev)" >&2; exit 1; }
done
cc -O1 -o "$tmp/matrices" "$root/tests/c/matrices.c" $(pkg-config --cflags --libs osmesa glu) -lGL
"$tmp/matrices" > "$here/gl_matrices.txt"
echo "wrote $here/gl_matrices.txt ($(wc -l < "$here/gl_matrices.txt") matrices, OSMesa $(pkg-config --modversion osmesa))"
