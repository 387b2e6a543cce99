#!/bin/sh
# Regenerates the POV-Ray reference pictures of the ray tracer's tests
# (crates/grafika/tests/povray_reference.rs): each NAME.json here is converted one to one by
# `grafika povray` (crates/grafika/src/scene/povray.rs) and rendered by Debian's POV-Ray 3.7
# without anti-aliasing, at full quality, with linear output, into NAME.png.
# Run from anywhere; needs `povray` (apt-get install povray).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
cargo build --release -q -p grafika-cli --manifest-path "$root/Cargo.toml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scene in "$here"/*.json; do
    name=$(basename "$scene" .json)
    size=$(python3 -c "import json,sys; i=json.load(open(sys.argv[1]))['image']; print(i['width'], i['height'])" "$scene")
    set -- $size
    "$root/target/release/grafika" povray "$scene" --pov "$work/$name.pov"
    (cd "$work" && povray -D -V +I"$name.pov" +O"$name.png" +W"$1" +H"$2" -A +Q9 File_Gamma=1.0 +FN >/dev/null 2>&1) \
        || { echo "povray failed on $name" >&2; exit 1; }
    cp "$work/$name.png" "$here/$name.png"
    echo "wrote $here/$name.png ($1 x $2)"
done
povray --version 2>&1 | head -1
