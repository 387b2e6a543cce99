#!/usr/bin/env bash
# The before/after picture check of speed work (issue 19): every committed C program that writes
# pictures — the OSMesa test programs of tests/c (OUT_PREFIX-NAME.ppm), the GLUT exercises of
# tests/c/exercises (GRAFIKA_OUTPUT) and the benchmark's eight scenes (benches/c/pipeline.c,
# PIPELINE_DUMP) — built once against Debian's headers and run unmodified on grafika's library
# from BEFORE=DIR (a copy of target/gl made at the older commit) with GRAFIKA_THREADS=1, and on
# this checkout's target/gl with GRAFIKA_THREADS=1, 2 and 8. Every picture must be
# byte-identical to the one before; the script prints how many it compared and exits 1 on any
# difference, naming the file.
# Needs gcc, libosmesa6-dev, libglu1-mesa-dev and freeglut3-dev; builds target/gl (cargo xtask gl).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
before="${BEFORE:?BEFORE=DIR: the library directory to compare with (a copy of target/gl)}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
(cd "$root" && cargo xtask gl >/dev/null)
osmesa="gl_programs gl_textures gl_transfer glu_programs lit_scenes gl_exercises"
exercises="three_points line gouraud_triangle polygon midpoint_circle stippled_pentagon die lit_die rainbow animation projected_shadow shadow_volume"
for p in $osmesa; do
    cc -O2 -o "$tmp/$p" "$root/tests/c/$p.c" -I"$root/tests/c" -lOSMesa -lGLU -lGL -lm
done
cc -O2 -o "$tmp/glut_programs" "$root/tests/c/glut_programs.c" -I"$root/tests/c" -lglut -lGLU -lGL -lm
for p in $exercises; do
    cc -O2 -o "$tmp/$p" "$root/tests/c/exercises/$p.c" -I"$root/tests/c/exercises" -lglut -lGLU -lGL -lm
done
cc -O2 -o "$tmp/pipeline" "$root/benches/c/pipeline.c" -lOSMesa -lGLU -lGL -lm
# Runs every program on library directory $1 with $2 threads, its pictures into directory $3.
pictures() {
    local lib="$1" threads="$2" out="$3"
    mkdir -p "$out"
    export LD_LIBRARY_PATH="$lib" GRAFIKA_THREADS="$threads"
    for p in $osmesa; do
        "$tmp/$p" "$out/$p" >/dev/null
    done
    GRAFIKA_OUTPUT="$out/unused.png" "$tmp/glut_programs" "$out/glut_programs" >/dev/null
    rm -f "$out/unused.png"
    for p in $exercises; do
        frames=1
        [ "$p" = animation ] && frames=10
        GRAFIKA_OUTPUT="$out/$p.png" GRAFIKA_FRAMES="$frames" "$tmp/$p" >/dev/null
    done
    PIPELINE_DUMP="$out/pipeline" "$tmp/pipeline" 1 >/dev/null 2>&1
    unset LD_LIBRARY_PATH GRAFIKA_THREADS
}
pictures "$before" 1 "$tmp/before"
status=0
count=0
for threads in 1 2 8; do
    pictures "$root/target/gl" "$threads" "$tmp/after-$threads"
    for f in "$tmp/before"/*; do
        name="$(basename "$f")"
        count=$((count + 1))
        if ! cmp -s "$f" "$tmp/after-$threads/$name"; then
            echo "differs: $name on $threads thread(s)"
            status=1
        fi
    done
done
echo "$count pictures compared ($(ls "$tmp/before" | wc -l) programs' pictures × 3 thread counts), $([ $status = 0 ] && echo "all identical" || echo "some differ")"
exit $status
