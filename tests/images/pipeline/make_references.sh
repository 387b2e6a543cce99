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
    python3 - "$here/$scene.png" "$tmp/softpipe-$scene.png" <<'PY'
import sys, zlib, struct
def read(path):
    data = open(path, "rb").read()
    pos, chunks = 8, []
    while pos < len(data):
        n = struct.unpack(">I", data[pos:pos + 4])[0]
        chunks.append((data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]))
        pos += 12 + n
    w, h = struct.unpack(">II", chunks[0][1][:8])
    raw = zlib.decompress(b"".join(c for t, c in chunks if t == b"IDAT"))
    return w, h, [raw[y * (3 * w + 1) + 1:(y + 1) * (3 * w + 1)] for y in range(h)]
w, h, a = read(sys.argv[1]); _, _, b = read(sys.argv[2])
diffs = [abs(a[y][i] - b[y][i]) for y in range(h) for i in range(3 * w)]
bad = sum(1 for y in range(h) for x in range(w) if max(abs(a[y][3 * x + c] - b[y][3 * x + c]) for c in range(3)) > 2)
print("%s: llvmpipe vs softpipe: max channel difference %d, %d pixels differ by more than 2" % (sys.argv[1].split("/")[-1], max(diffs), bad))
PY
done
