#!/bin/bash
# A grafika render in pieces with GNU parallel, on this machine or on others over ssh:
#   render.sh tiles N SCENE.json ALGORITHM OUT_DIR [PARALLEL OPTIONS...]
#       the N tiles into OUT_DIR/tile-I.png, then OUT_DIR/picture.png
#   render.sh frames A B SCENE.json ALGORITHM OUT_DIR [PARALLEL OPTIONS...]
#       frames A..B into OUT_DIR/frame-FFFF.png
# PARALLEL OPTIONS go to parallel: --jobs 4, --sshlogin 2/alice,2/bob (the machines then need
# grafika at GRAFIKA and the scene and OUT_DIR at the same paths, e.g. on NFS; add
# --sshlogin :, for this machine too). A valid piece already there is kept, so rerunning after
# a failure renders only what is missing. Exit status: parallel's, then the merge's.
set -eu
grafika=${GRAFIKA:-grafika}
mode=${1:?tiles or frames}
shift
case "$mode" in
tiles)
    count=${1:?N} scene=${2:?SCENE.json} algorithm=${3:?ALGORITHM} out=${4:?OUT_DIR}
    shift 4
    mkdir -p "$out"
    seq 0 $((count - 1)) | parallel --will-cite --quote --halt now,fail=1 "$@" \
        "$grafika" render "$scene" --algorithm "$algorithm" --threads 1 \
        --tile "{}/$count" --png "$out/tile-{}.png"
    tiles=()
    for ((i = 0; i < count; i++)); do tiles+=("$out/tile-$i.png"); done
    exec "$grafika" merge "${tiles[@]}" --count "$count" --png "$out/picture.png"
    ;;
frames)
    first=${1:?A} last=${2:?B} scene=${3:?SCENE.json} algorithm=${4:?ALGORITHM} out=${5:?OUT_DIR}
    shift 5
    mkdir -p "$out"
    seq "$first" "$last" | parallel --will-cite --quote --halt now,fail=1 "$@" \
        "$grafika" render "$scene" --algorithm "$algorithm" --threads 1 \
        --frames "{}..{}" --png "$out/frame-####.png"
    ;;
*)
    echo "render.sh: the first argument is tiles or frames, not $mode" >&2
    exit 2
    ;;
esac
