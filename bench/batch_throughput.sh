#!/usr/bin/env bash
# Scenes a second of a batch of generated scenes without rendering, as issue 34 measures it:
# `scenes generate --family all --count COUNT --seed 1`, then `batch --no-render` with every
# default output (the report included), then again with --figures none. Each is timed as a
# whole command (start-up and report included), with the largest process's peak resident set
# (GNU time's %M: the batch or a worker, whichever is larger), the largest sum over all its
# processes at one moment, and the batch's own account of its workers. With OTHER, the same batches with that binary too, one after the other (it may
# not know --figures: then only the default run).
#   bench/batch_throughput.sh [COUNT] [OTHER_MOCAPNAV]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BIN="${MOCAPNAV_BIN:-$ROOT/build/release/src/app/mocapnav}"
count="${1:-1000}" other="${2:-}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$BIN" scenes generate --family all --count "$count" --seed 1 -o "$out/scenes" >/dev/null

# The resident sets of a process and all its descendants, summed (KB): an upper bound on what
# they use together, since pages they share (the binary's text) count once per process.
tree_rss_kb() {
    local pids=("$1") i=0 kids
    while [[ $i -lt ${#pids[@]} ]]; do
        kids=$(pgrep -P "${pids[$i]}" || true)
        [[ -n $kids ]] && pids+=($kids)
        i=$((i + 1))
    done
    ps -o rss= -p "$(IFS=,; echo "${pids[*]}")" 2>/dev/null | awk '{s += $1} END {print s + 0}'
}

# run LABEL BINARY [batch options]: one timed batch into a fresh folder, its processes' summed
# resident set sampled twice a second.
run() {
    local label="$1" bin="$2"
    shift 2
    rm -rf "$out/run"
    local t0 t1
    t0=$(date +%s.%N)
    /usr/bin/time -f "%M" -o "$out/rss" "$bin" batch "$out/scenes/batch.yaml" -o "$out/run" \
        --no-render "$@" >"$out/stdout" 2>"$out/stderr" &
    local pid=$! tree=0 now
    while kill -0 "$pid" 2>/dev/null; do
        now=$(tree_rss_kb "$pid")
        [[ ${now:-0} -gt $tree ]] && tree=$now
        sleep 0.5
    done
    wait "$pid" || true
    t1=$(date +%s.%N)
    awk -v l="$label" -v n="$count" -v a="$t0" -v b="$t1" -v rss="$(tail -1 "$out/rss")" \
        -v tree="$tree" 'BEGIN {
        printf "%-34s %6d scenes in %7.1f s: %6.2f scenes/s, largest process %4.0f MB, " \
               "all its processes at once %4.0f MB\n", l, n, b - a, n / (b - a), rss / 1024,
               tree / 1024 }'
    grep -E '^  [0-9]+ run at' "$out/stdout" | sed 's/^ */    batch: /' || true
}

run "this binary, every default output" "$BIN"
run "this binary, --figures none" "$BIN" --figures none
if [[ -n $other ]]; then
    run "$(basename "$other"), every default output" "$other"
    if "$other" batch --help 2>/dev/null | grep -q -- --figures; then
        run "$(basename "$other"), --figures none" "$other" --figures none
    fi
fi
