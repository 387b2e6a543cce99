#!/bin/bash
# The merge after the tiles (submit.sh submits it with --dependency=afterok on the array):
#   sbatch merge.sbatch N OUT_DIR
# Writes OUT_DIR/picture.png, or fails naming the missing and corrupt tiles (nothing written).
#SBATCH --job-name=grafika-merge
#SBATCH --cpus-per-task=1
set -eu
grafika=${GRAFIKA:-grafika}
count=${1:?N} out=${2:?OUT_DIR}
tiles=()
for ((i = 0; i < count; i++)); do tiles+=("$out/tile-$i.png"); done
exec "$grafika" merge "${tiles[@]}" --count "$count" --png "$out/picture.png"
