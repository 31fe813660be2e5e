#!/usr/bin/env bash
# The paper batch with --jobs 1 and --jobs 2, one after the other in one run, on this machine:
# wall times, speed-up and parallel efficiency. With --jobs 1 the scenarios run one at a time
# but each renders on every core; --jobs 2 overlaps the serial parts (planning, synthesis,
# PNG writing, encoding) of one scenario with the rendering of another.
#   bench/batch_scaling.sh [BATCH.yaml] [extra batch options]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BIN="${MOCAPNAV_BIN:-$ROOT/build/release/src/app/mocapnav}"
BATCH="${1:-$ROOT/scenes/paper.yaml}"
shift || true
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
declare -A wall
for jobs in 1 2; do
    start=$(date +%s.%N)
    "$BIN" batch "$BATCH" -o "$out/jobs$jobs" --jobs "$jobs" --force --no-report "$@" >/dev/null 2>&1
    wall[$jobs]=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
done
awk -v t1="${wall[1]}" -v t2="${wall[2]}" -v n="$(nproc)" 'BEGIN {
    printf "jobs 1: %.1f s\njobs 2: %.1f s\nspeed-up %.2f (parallel efficiency %.0f%% for 2 jobs on %d hardware threads)\n",
           t1, t2, t1 / t2, 50 * t1 / t2, n }'
