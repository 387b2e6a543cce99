#!/bin/bash
# One piece of a grafika render per Slurm array task (see README.md beside this file):
#   sbatch --array=0-15 render.sbatch tiles 16 SCENE.json ALGORITHM OUT_DIR
#   sbatch --array=0-7  render.sbatch frames SCENE.json ALGORITHM OUT_DIR
# Task I renders tile I of N into OUT_DIR/tile-I.png, or frame I into OUT_DIR/frame-IIII.png.
# A valid piece already there is kept (grafika says "skipped"), so rerunning is safe.
# GRAFIKA names the grafika binary (default: grafika on PATH); the task's threads are its CPUs.
#SBATCH --job-name=grafika-render
#SBATCH --cpus-per-task=1
set -eu
grafika=${GRAFIKA:-grafika}
task=${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=...}
threads=${SLURM_CPUS_PER_TASK:-1}
mode=${1:?tiles or frames}
shift
case "$mode" in
tiles)
    count=${1:?N} scene=${2:?SCENE.json} algorithm=${3:?ALGORITHM} out=${4:?OUT_DIR}
    mkdir -p "$out"
    exec "$grafika" render "$scene" --algorithm "$algorithm" --threads "$threads" \
        --tile "$task/$count" --png "$out/tile-$task.png"
    ;;
frames)
    scene=${1:?SCENE.json} algorithm=${2:?ALGORITHM} out=${3:?OUT_DIR}
    mkdir -p "$out"
    exec "$grafika" render "$scene" --algorithm "$algorithm" --threads "$threads" \
        --frames "$task..$task" --png "$out/frame-####.png"
    ;;
*)
    echo "render.sbatch: the first argument is tiles or frames, not $mode" >&2
    exit 2
    ;;
esac
