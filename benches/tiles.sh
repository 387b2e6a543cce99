#!/bin/bash
# The cost of splitting a render into tiles (issue 22): wall time of the one-process render
# (2 threads) against N = 1, 4, 16, 64 tiles run by deploy/parallel/render.sh on this
# machine (--jobs 2, one thread a tile), merge included. Scenes: Whitted's at 1920x1080
# (cheap set-up) and the 1,000,000-triangle terrain at 1280x720 (scene load and BVH build in
# every tile). Usage: bash benches/tiles.sh [grafika binary]; prints a Markdown table.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
grafika=${1:-$root/target/release/grafika}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$grafika" scene terrain --json "$work/terrain.json" > /dev/null
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
echo "| scene | one process, 2 threads | 1 tile | 4 tiles | 16 tiles | 64 tiles |"
echo "|---|---|---|---|---|---|"
for spec in "whitted:$root/scenes/whitted.json:1920:1080" "terrain:$work/terrain.json:1280:720"; do
    IFS=: read -r name scene w h <<< "$spec"
    # The scene at the benchmark's size, so that tiles and the one-process render agree.
    sized="$work/$name-sized.json"
    python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['image']['width']=int(sys.argv[2]); s['image']['height']=int(sys.argv[3]); json.dump(s, open(sys.argv[4],'w'))" "$scene" "$w" "$h" "$sized"
    one=$(seconds "$grafika" render "$sized" --algorithm ray-trace --threads 2 --png "$work/$name.png")
    row="| $name ${w}x$h | $(printf %.2f "$one") s"
    for n in 1 4 16 64; do
        t=$(seconds env GRAFIKA="$grafika" bash "$root/deploy/parallel/render.sh" tiles "$n" "$sized" ray-trace "$work/$name-$n" --jobs 2)
        cmp -s "$work/$name.png" "$work/$name-$n/picture.png" || { echo "$name: $n tiles differ" >&2; exit 1; }
        row="$row | $(printf %.2f "$t") s"
    done
    echo "$row |"
done
