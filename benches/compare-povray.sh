#!/usr/bin/env bash
# The ray tracer against POV-Ray 3.7 (Debian's povray) on the issue's three scenes, written by
# `grafika scene` and converted one to one by `grafika povray`:
#   whitted       scenes/whitted.json, 800x600, depth 5 (a mirror and a glass sphere);
#   sphere-field  1024 reflective spheres on a checkered plane, 1024x768, depth 5;
#   terrain       a 1,000,000-triangle height field with one shadowing light, 1024x768.
# Each at 1 and 2 threads (grafika --threads N, POV-Ray +WTN), POV-Ray with -A +Q9 and linear
# output; the configurations alternate within each of REPS rounds (default 3) and the table gives
# medians. "trace" is the tracing alone (grafika: the time on its stderr line; POV-Ray: its Trace
# Time), "whole run" the process's wall-clock time including reading the scene and building the
# hierarchy (POV-Ray: parsing and bounding). Speed = POV-Ray's time / grafika's (above 1: grafika
# is faster). The last column checks the pictures agree: pixels differing by more than 1/255.
# Needs povray and python3; builds grafika in release mode.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
reps="${REPS:-3}"
(cd "$root" && cargo build --release -q -p grafika-cli)
g="$root/target/release/grafika"
scenes="${SCENES:-whitted sphere-field terrain}"
for s in $scenes; do
    "$g" scene "$s" --json "$tmp/$s.json" >/dev/null
    "$g" povray "$tmp/$s.json" --pov "$tmp/$s.pov" >/dev/null
done
size() { python3 -c "import json,sys; i=json.load(open(sys.argv[1]))['image']; print(i['width'], i['height'])" "$1"; }
for r in $(seq "$reps"); do
    for s in $scenes; do
        read -r w h < <(size "$tmp/$s.json")
        for t in 1 2; do
            start=$(date +%s.%N)
            line=$("$g" render "$tmp/$s.json" --algorithm ray-trace --png "$tmp/$s-grafika.png" --threads "$t" 2>&1 >/dev/null | grep '^ray-trace:')
            end=$(date +%s.%N)
            trace=$(sed -n 's/.* in \([0-9.]*\) s, .*/\1/p' <<<"$line")
            echo "grafika $s $t $trace $(python3 -c "print($end - $start)")" >> "$tmp/times"
            start=$(date +%s.%N)
            out=$(cd "$tmp" && povray -D -V +I"$s.pov" +O"$s-povray.png" +W"$w" +H"$h" -A +Q9 File_Gamma=1.0 +WT"$t" 2>&1)
            end=$(date +%s.%N)
            trace=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' <<<"$out")
            echo "povray $s $t $trace $(python3 -c "print($end - $start)")" >> "$tmp/times"
        done
        python3 "$root/tests/images/compare_png.py" "$tmp/$s-grafika.png" "$tmp/$s-povray.png" 1 \
            | sed -n "s/.*, \([0-9]*\) pixels.*/$s \1/p" > "$tmp/agree-$s"
    done
    echo "round $r of $reps done" >&2
done
python3 - "$tmp" "$reps" "$scenes" <<'PY'
import os, statistics, sys
tmp, reps, scenes = sys.argv[1], sys.argv[2], sys.argv[3].split()
t = {}
for line in open(os.path.join(tmp, "times")):
    who, s, n, trace, wall = line.split()
    t.setdefault((who, s, n), []).append((float(trace), float(wall)))
med = {k: (statistics.median(a for a, _ in v), statistics.median(b for _, b in v)) for k, v in t.items()}
print(f"medians of {reps} rounds, seconds; speed = POV-Ray / grafika")
print("| scene | threads | POV-Ray trace | grafika trace | speed | POV-Ray whole run | grafika whole run | speed | pixels > 1/255 apart |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for s in scenes:
    agree = open(os.path.join(tmp, f"agree-{s}")).read().split()[1]
    for n in ("1", "2"):
        (pt, pw), (gt, gw) = med[("povray", s, n)], med[("grafika", s, n)]
        print(f"| {s} | {n} | {pt:.3f} | {gt:.3f} | {pt / gt:.2f}× | {pw:.2f} | {gw:.2f} | {pw / gw:.2f}× | {agree} |")
PY
