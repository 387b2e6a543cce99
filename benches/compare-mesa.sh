#!/usr/bin/env bash
# The issue-5 pipeline benchmark on grafika and on Mesa (OSMesa: llvmpipe with 1 and 2 threads,
# softpipe), one after the other in one run. Needs libosmesa6-dev, libglu1-mesa-dev and gcc.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
frames="${FRAMES:-7}"
cc -O2 -o "$tmp/pipeline" "$root/benches/c/pipeline.c" $(pkg-config --cflags --libs osmesa glu) -lGL -lm
echo "== grafika (GRAFIKA_BENCH_THREADS=1,2)"
(cd "$root" && GRAFIKA_BENCH_FRAMES="$frames" cargo bench -q -p grafika --bench pipeline 2>/dev/null)
for t in 1 2; do
    echo "== Mesa llvmpipe, LP_NUM_THREADS=$t"
    GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=$t "$tmp/pipeline" "$frames" 2>/dev/null
done
echo "== Mesa softpipe"
GALLIUM_DRIVER=softpipe "$tmp/pipeline" 3 2>/dev/null
