#!/usr/bin/env bash
# The ray tracer's ray rate on the 1,000,000-triangle terrain (`grafika scene terrain`) against
# Embree 3 (Debian's libembree-dev) casting the same rays: one primary ray per pixel centre of
# the scene's 1024x768 camera and a shadow ray to its light from every hit facing it
# (benches/embree/rays.cpp: rtcIntersect1 and rtcOccluded1 on Embree's default BVH). grafika's
# count is the same rays (its stderr line), and its time includes shading them; Embree's is the
# queries alone. Both at 1 and 2 threads, alternating within each of REPS rounds (default 3);
# medians. Needs g++, libembree-dev and python3.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
reps="${REPS:-3}"
(cd "$root" && cargo build --release -q -p grafika-cli)
g="$root/target/release/grafika"
g++ -O2 -std=c++17 -o "$tmp/rays" "$root/benches/embree/rays.cpp" -lembree3 -lpthread
"$g" scene terrain --json "$tmp/terrain.json" >/dev/null
# The camera and the light, as the scene file has them.
args=$(python3 - "$tmp/terrain.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
c, l, i = s["camera"], s["lights"][0]["position"], s["image"]
print(i["width"], i["height"], *c["eye"], *c["look_at"], *c["up"], c["vfov_deg"], *l, 0)
PY
)
for r in $(seq "$reps"); do
    for t in 1 2; do
        line=$("$g" render "$tmp/terrain.json" --algorithm ray-trace --png "$tmp/t.png" --threads "$t" 2>&1 >/dev/null | grep '^ray-trace:')
        echo "grafika $t $(sed -n 's/^ray-trace: \([0-9]*\) rays.* in \([0-9.]*\) s, .* built in \([0-9.]*\) s/\1 \2 \3/p' <<<"$line")" >> "$tmp/times"
        line=$("$tmp/rays" "$tmp/terrain.obj" "$t" $args)
        echo "embree $t $(sed -n 's/.* built in \([0-9.]*\) s; \([0-9]*\) rays .* in \([0-9.]*\) s, .*/\2 \3 \1/p' <<<"$line")" >> "$tmp/times"
    done
    echo "round $r of $reps done" >&2
done
python3 - "$tmp/times" "$reps" <<'PY'
import statistics, sys
t = {}
for line in open(sys.argv[1]):
    who, n, rays, secs, build = line.split()
    t.setdefault((who, n), []).append((int(rays), float(secs), float(build)))
print(f"1,000,000-triangle terrain, 1024x768, primary + shadow rays; medians of {sys.argv[2]} rounds")
print("| threads | Embree rays | Embree Mrays/s | grafika rays | grafika Mrays/s | grafika / Embree | Embree build s | grafika build s |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for n in ("1", "2"):
    e, g = t[("embree", n)], t[("grafika", n)]
    er = statistics.median(r / s / 1e6 for r, s, _ in e)
    gr = statistics.median(r / s / 1e6 for r, s, _ in g)
    eb = statistics.median(b for _, _, b in e)
    gb = statistics.median(b for _, _, b in g)
    print(f"| {n} | {e[0][0]:,} | {er:.2f} | {g[0][0]:,} | {gr:.2f} | {gr / er:.2f}× | {eb:.3f} | {gb:.3f} |")
PY
