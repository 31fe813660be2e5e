#!/usr/bin/env bash
# The project's own CI image regression, as a user's CI would run it: renders the four paper
# scenes small (scenes/paper-ci.yaml) under one Embree ISA (auto: the best this CPU runs) and
# compares them with the committed baseline (tests/regression/baseline). Exit 0 within
# tolerance, 1 on a regression (the triage page is OUT/compare/index.html), 77 when this CPU
# lacks the ISA or there is no mocap data (ctest shows a skip).
#   run.sh ISA MOCAPNAV SOURCE_DIR OUT
set -euo pipefail
isa=$1 mocapnav=$2 src=$3 out=$4
case $isa in
    sse4.2) need=sse4_2 ;;
    avx) need=avx ;;
    avx2) need=avx2 ;;
    avx512) need="avx512f avx512dq avx512cd avx512bw avx512vl" ;;
    auto) need="" ;;
    *) echo "unknown ISA $isa" >&2; exit 2 ;;
esac
flags=" $(grep -m1 '^flags' /proc/cpuinfo | cut -d: -f2) "
for f in $need; do
    if [[ $flags != *" $f "* ]]; then
        echo "[skip] this CPU has no $isa ($f)"
        exit 77
    fi
done
if [[ -z ${MOCAPNAV_MOCAP:-} && ! -f $src/data/cmu/MANIFEST.tsv ]]; then
    [[ ${MOCAPNAV_REQUIRE_DATA:-} == 1 ]] && { echo "no mocap data in $src/data/cmu" >&2; exit 1; }
    echo "[skip] no mocap data (ci/setup links data/cmu)"
    exit 77
fi
rm -rf "$out"
exec "$mocapnav" batch "$src/scenes/paper-ci.yaml" -o "$out" --embree-isa "$isa" \
    --baseline "$src/tests/regression/baseline" --tolerance "$src/tests/regression/tolerance.yaml"
