#!/usr/bin/env bash
# mocapnav compare against OpenImageIO's idiff run on each frame pair in a loop, in one run on
# this machine: the time of each and their ratio (the issue's goal: at most 0.5). Both sides
# are batch output folders of the same batch (e.g. the paper batch rendered under two Embree
# ISAs); idiff gets the same per-pixel threshold and fail fraction as compare's defaults.
#   bench/compare_vs_idiff.sh BASELINE_BATCH CANDIDATE_BATCH
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BIN="${MOCAPNAV_BIN:-$ROOT/build/release/src/app/mocapnav}"
a=$1 b=$2
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
pairs=0
start=$(date +%s.%N)
for f in "$a"/*/frames/*.png; do
    rel=${f#"$a"/}
    idiff -q -fail 0.02 -failpercent 0.5 "$f" "$b/$rel" >/dev/null 2>&1 || true
    pairs=$((pairs + 1))
done
idiff_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
start=$(date +%s.%N)
"$BIN" compare "$a" "$b" -o "$out/compare" >/dev/null || true
compare_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
awk -v n="$pairs" -v i="$idiff_s" -v c="$compare_s" -v cores="$(nproc)" 'BEGIN {
    printf "%d frame pairs on %d cores\n", n, cores
    printf "idiff loop        %7.1f s (%.0f ms a pair)\n", i, 1000 * i / n
    printf "mocapnav compare  %7.1f s (%.0f ms a pair; PSNR, SSIM, FLIP, heat maps, the page)\n", c, 1000 * c / n
    printf "ratio             %7.2f (goal: at most 0.5)\n", c / i
}'
