#!/bin/bash
# Submits what is still to do of a grafika render to Slurm (see README.md beside this file):
#   submit.sh tiles N SCENE.json ALGORITHM OUT_DIR [SBATCH OPTIONS...]
#       an array job of the tiles not yet valid in OUT_DIR, then the merge into
#       OUT_DIR/picture.png once they all succeed (--dependency=afterok)
#   submit.sh frames A B SCENE.json ALGORITHM OUT_DIR [SBATCH OPTIONS...]
#       an array job of the frames A..B not yet valid in OUT_DIR (OUT_DIR/frame-FFFF.png)
# Prints "array JOBID: tiles|frames LIST" and "merge JOBID" (or "nothing to render").
# GRAFIKA names the grafika binary (default: grafika on PATH); it is passed to the jobs.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
grafika=${GRAFIKA:-grafika}
export GRAFIKA=$grafika
mode=${1:?tiles or frames}
shift
case "$mode" in
tiles)
    count=${1:?N} scene=${2:?SCENE.json} algorithm=${3:?ALGORITHM} out=${4:?OUT_DIR}
    shift 4
    mkdir -p "$out"
    tiles=()
    for ((i = 0; i < count; i++)); do tiles+=("$out/tile-$i.png"); done
    todo=$("$grafika" merge "${tiles[@]}" --count "$count" --missing)
    dependency=()
    if [ -n "$todo" ]; then
        array=$(sbatch --parsable --array="$todo" --output="$out/slurm-%A_%a.out" "$@" \
            "$here/render.sbatch" tiles "$count" "$scene" "$algorithm" "$out")
        echo "array $array: tiles $todo"
        dependency=(--dependency="afterok:$array")
    else
        echo "nothing to render"
    fi
    merge=$(sbatch --parsable "${dependency[@]}" --output="$out/slurm-merge-%j.out" "$@" \
        "$here/merge.sbatch" "$count" "$out")
    echo "merge $merge"
    ;;
frames)
    first=${1:?A} last=${2:?B} scene=${3:?SCENE.json} algorithm=${4:?ALGORITHM} out=${5:?OUT_DIR}
    shift 5
    mkdir -p "$out"
    todo=()
    for ((f = first; f <= last; f++)); do
        frame=$(printf '%s/frame-%04d.png' "$out" "$f")
        [ -n "$("$grafika" merge "$frame" --count 1 --missing)" ] && todo+=("$f")
    done
    if [ ${#todo[@]} -eq 0 ]; then
        echo "nothing to render"
        exit 0
    fi
    list=$(IFS=,; echo "${todo[*]}")
    array=$(sbatch --parsable --array="$list" --output="$out/slurm-%A_%a.out" "$@" \
        "$here/render.sbatch" frames "$scene" "$algorithm" "$out")
    echo "array $array: frames $list"
    ;;
*)
    echo "submit.sh: the first argument is tiles or frames, not $mode" >&2
    exit 2
    ;;
esac
