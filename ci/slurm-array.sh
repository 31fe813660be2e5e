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
# extra batch options (e.g. --no-render, --mocap DIR) from MOCAPNAV_BATCH_ARGS. The merge
# job's report lists a scenario whose shard died or was cancelled as "missing", and exits 1
# unless every scenario finished. With MOCAPNAV_SLURM_WAIT=1 this script waits for the merge
# job and exits with its status (sbatch --wait).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BATCH="${1:-scenes/paper.yaml}"
OUT="${2:-renders}"
SHARDS="${3:-4}"
BIN="${MOCAPNAV_BIN:-$ROOT/build/release/src/app/mocapnav}"
[[ -x "$BIN" ]] || { echo "error: $BIN not built (run cmake --build --preset release)" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "error: sbatch not found: this script needs Slurm" >&2; exit 2; }
[[ -f "$BATCH" ]] || { echo "error: $BATCH: no such batch file" >&2; exit 2; }
mkdir -p "$OUT/logs"
# Absolute, since the jobs run from the checkout, wherever this was started.
BATCH="$(cd "$(dirname "$BATCH")" && pwd)/$(basename "$BATCH")"
OUT="$(cd "$OUT" && pwd)"

array_job=$(sbatch --parsable --array="1-$SHARDS" --job-name=mocapnav-batch \
    --cpus-per-task="${MOCAPNAV_CPUS:-2}" --output="$OUT/logs/shard-%a.log" \
    --wrap="cd '$ROOT' && '$BIN' batch '$BATCH' -o \"$OUT/shard-\$SLURM_ARRAY_TASK_ID\" \
            --shard \$SLURM_ARRAY_TASK_ID/$SHARDS --jobs \${SLURM_CPUS_PER_TASK:-2} --no-report ${MOCAPNAV_BATCH_ARGS:-}")

# afterany: a shard with a failed scenario exits 1, and its failure belongs in the report.
merge=(sbatch --parsable --dependency="afterany:$array_job" --job-name=mocapnav-report
    --output="$OUT/logs/report.log"
    --wrap="cd '$ROOT' && '$BIN' report $(for i in $(seq 1 "$SHARDS"); do printf "'%s' " "$OUT/shard-$i"; done) -o '$OUT' --batch '$BATCH'")
echo "submitted shards as job $array_job (array 1-$SHARDS)"
if [[ "${MOCAPNAV_SLURM_WAIT:-0}" == 1 ]]; then
    echo "waiting for the report job"
    status=0
    "${merge[@]}" --wait || status=$?
    echo "report job finished with exit status $status: $OUT/index.html"
    exit "$status"
fi
merge_job=$("${merge[@]}")
echo "submitted the report as job $merge_job; when done: $OUT/index.html"
