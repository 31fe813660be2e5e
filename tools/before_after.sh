#!/usr/bin/env bash
# Still frames of each scenario of a batch's output, before and after a change, at the same
# frame numbers: OLD_BIN (a mocapnav built before the change) redraws each scenario's own
# motion.bvh at four frames evenly spread over it (0, 1/3, 2/3, last) with the batch's camera
# and size; the batch's own frames are the after. Both go to SCENARIO/before_after/, which
# the report shows beside each other (rebuild it: mocapnav report BATCH_OUT).
#   tools/before_after.sh OLD_BIN BATCH_OUT [RENDER OPTIONS...]   e.g. --camera demo --size 960x540
set -euo pipefail
old=${1:?usage: tools/before_after.sh OLD_BIN BATCH_OUT [RENDER OPTIONS...]}
out=${2:?usage: tools/before_after.sh OLD_BIN BATCH_OUT [RENDER OPTIONS...]}
shift 2
options=("$@")
[[ ${#options[@]} -gt 0 ]] || options=(--camera demo --size 960x540 --spp 2)
root=$(cd "$(dirname "$0")/.." && pwd)
for dir in "$out"/*/; do
    dir=${dir%/}
    [[ -f $dir/motion.bvh && -f $dir/metrics.json && -d $dir/frames ]] || continue
    scene=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["scene_file"])' "$dir/metrics.json")
    [[ $scene = /* ]] || scene=$root/$scene
    n=$(find "$dir/frames" -maxdepth 1 -name 'frame_*.png' | wc -l)
    (( n > 0 )) || continue
    mkdir -p "$dir/before_after"
    for k in 0 1 2 3; do
        f=$(( k * (n - 1) / 3 ))
        name=$(printf 'frame_%05d.png' "$f")
        [[ -f $dir/frames/$name ]] || continue
        tmp=$(mktemp -d)
        "$old" render "$scene" --motion "$dir/motion.bvh" -o "$tmp" "${options[@]}" \
            --frames "$f:$f" --no-contact-sheets >/dev/null
        mv "$tmp/frames/$name" "$dir/before_after/before_$(printf '%05d' "$f").png"
        cp "$dir/frames/$name" "$dir/before_after/after_$(printf '%05d' "$f").png"
        rm -rf "$tmp"
    done
    echo "$(basename "$dir"): $(ls "$dir/before_after" | wc -l) stills"
done
