#!/usr/bin/env bash
# The pipeline benchmark (benches/c/pipeline.c: (a) a lit 199,712-triangle sphere from vertex
# arrays, (b) 200 large smooth triangles, (c) 100,000 one-pixel lines, (d) the sphere in
# immediate mode, (e) the sphere from a display list, (f) the triangles of (b) with a trilinear
# 256x256 mipmapped texture, (g) 20,000 400-pixel lines, (h) the triangles of (b) depth-tested
# front to back, 1024x768) as one C program built once against
# Debian's OSMesa, run unmodified on Mesa llvmpipe (LP_NUM_THREADS=1, 2), Mesa softpipe, and
# grafika through its C ABI (LD_LIBRARY_PATH=target/gl, GRAFIKA_THREADS=1, 2). The
# configurations alternate within each of REPS rounds (default 5); each run reports the median
# of FRAMES frames (default 5) per scene, and the table gives the median over rounds and the
# ratios grafika/llvmpipe and grafika/softpipe as speed (above 1: grafika is faster).
# BEFORE=DIR adds grafika's library from DIR (e.g. a copy of target/gl from an older commit)
# as configurations before-1 and before-2, for a before/after table in the same run.
# Needs gcc, libosmesa6-dev, libglu1-mesa-dev and python3; builds target/gl with cargo xtask gl.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
reps="${REPS:-5}"
frames="${FRAMES:-5}"
(cd "$root" && cargo xtask gl >/dev/null)
cc -O2 -o "$tmp/pipeline" "$root/benches/c/pipeline.c" $(pkg-config --cflags --libs osmesa glu) -lGL -lm
configs="llvmpipe-1 llvmpipe-2 grafika-1 grafika-2 softpipe${BEFORE:+ before-1 before-2}"
for r in $(seq "$reps"); do
    for c in $configs; do
        case $c in
            llvmpipe-*) env GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS="${c#llvmpipe-}" "$tmp/pipeline" "$frames" ;;
            grafika-*) env LD_LIBRARY_PATH="$root/target/gl" GRAFIKA_THREADS="${c#grafika-}" "$tmp/pipeline" "$frames" ;;
            softpipe) env GALLIUM_DRIVER=softpipe "$tmp/pipeline" 1 ;;
            before-*) env LD_LIBRARY_PATH="$BEFORE" GRAFIKA_THREADS="${c#before-}" "$tmp/pipeline" "$frames" ;;
        esac 2>/dev/null | sed -n "s/^(\([a-h]\))[^0-9]*[0-9,]*[^0-9]*\([0-9][0-9]*\.[0-9]*\) .*/$c \1 \2/p" >> "$tmp/times"
    done
    echo "round $r of $reps done" >&2
done
python3 - "$tmp/times" "$reps" "$frames" <<'PY'
import statistics, sys
times = {}
for line in open(sys.argv[1]):
    config, scene, ms = line.split()
    times.setdefault((config, scene), []).append(float(ms))
med = {k: statistics.median(v) for k, v in times.items()}
names = {"a": "(a) lit sphere, 199,712 triangles", "b": "(b) 200 large triangles", "c": "(c) 100,000 lines",
         "d": "(d) the sphere in immediate mode", "e": "(e) the sphere from a display list",
         "f": "(f) 200 textured triangles (trilinear)", "g": "(g) 20,000 long lines",
         "h": "(h) the triangles of (b) front to back, depth-tested"}
print(f"medians over {sys.argv[2]} rounds of {sys.argv[3]} frames (softpipe: 1 frame), ms")
print("| scene | llvmpipe 1 | grafika 1 | grafika/llvmpipe 1 | llvmpipe 2 | grafika 2 | grafika/llvmpipe 2 | softpipe | grafika 1/softpipe |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for s in "abcdefgh":
    m = lambda c: med[(c, s)]
    print(f"| {names[s]} | {m('llvmpipe-1'):.1f} | {m('grafika-1'):.1f} | {m('llvmpipe-1') / m('grafika-1'):.2f}× "
          f"| {m('llvmpipe-2'):.1f} | {m('grafika-2'):.1f} | {m('llvmpipe-2') / m('grafika-2'):.2f}× "
          f"| {m('softpipe'):.0f} | {m('softpipe') / m('grafika-1'):.1f}× |")
if ("before-1", "a") in med:
    print()
    print("| scene | before 1 | after 1 | before 2 | after 2 |")
    print("| --- | --- | --- | --- | --- |")
    for s in "abcdefgh":
        m = lambda c: med[(c, s)]
        print(f"| {names[s]} | {m('before-1'):.1f} | {m('grafika-1'):.1f} | {m('before-2'):.1f} | {m('grafika-2'):.1f} |")
PY
