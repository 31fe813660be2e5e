#!/usr/bin/env bash
# Runs a batch as a Slurm job array, one shard per array task, then merges the shards into
# one report with a job that waits for them all:
#
#   ci/slurm-array.sh [BATCH.yaml] [OUTDIR] [SHARDS]     (defaults: scenes/paper.yaml renders 4)
#
# Every task writes its scenarios under OUTDIR/shard-I (on a shared file system), so shards
# never touch each other's files; the merge job writes OUTDIR/index.html, report.md and
# metrics.csv from all of them. Build first (ci/demo or cmake --build --preset release).
# Extra sbatch options (partition, account, time) come from SBATCH_* environment variables;
# extra batch options (e.g. --no-render, --mocap DIR) from MOCAPNAV_BATCH_ARGS.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BATCH="${1:-scenes/paper.yaml}"
OUT="${2:-renders}"
SHARDS="${3:-4}"
BIN="${MOCAPNAV_BIN:-$ROOT/build/release/src/app/mocapnav}"
[[ -x "$BIN" ]] || { echo "error: $BIN not built (run cmake --build --preset release)" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "error: sbatch not found: this script needs Slurm" >&2; exit 2; }
mkdir -p "$OUT/logs"

array_job=$(sbatch --parsable --array="1-$SHARDS" --job-name=mocapnav-batch \
    --cpus-per-task="${MOCAPNAV_CPUS:-2}" --output="$OUT/logs/shard-%a.log" \
    --wrap="cd '$ROOT' && '$BIN' batch '$BATCH' -o \"$OUT/shard-\$SLURM_ARRAY_TASK_ID\" \
            --shard \$SLURM_ARRAY_TASK_ID/$SHARDS --jobs \${SLURM_CPUS_PER_TASK:-2} --no-report ${MOCAPNAV_BATCH_ARGS:-}")

# afterany: a shard with a failed scenario exits 1, and its failure belongs in the report.
merge_job=$(sbatch --parsable --dependency="afterany:$array_job" --job-name=mocapnav-report \
    --output="$OUT/logs/report.log" \
    --wrap="cd '$ROOT' && '$BIN' report $(for i in $(seq 1 "$SHARDS"); do printf "'%s' " "$OUT/shard-$i"; done) -o '$OUT'")

echo "submitted shards as job $array_job (array 1-$SHARDS) and the report as job $merge_job"
echo "when done: $OUT/index.html"
