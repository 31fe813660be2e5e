#!/usr/bin/env bash
# ci/slurm-array.sh against a stand-in sbatch that runs each array task and the dependent
# merge job at once: the shards must cover the batch and merge into one report.
#   slurm_array_test.sh SOURCE_DIR MOCAPNAV_BINARY_DIR SCRATCH
set -euo pipefail
src="$1"; scratch="$3"
rm -rf "$scratch" && mkdir -p "$scratch/bin"
cat >"$scratch/bin/sbatch" <<'FAKE'
#!/usr/bin/env bash
# Minimal sbatch: --array=A-B runs the --wrap command once per task id, in order.
array="" wrap=""
for a in "$@"; do
  case "$a" in
    --array=*) array="${a#--array=}" ;;
    --wrap=*) wrap="${a#--wrap=}" ;;
  esac
done
if [[ -n "$array" ]]; then
  for i in $(seq "${array%-*}" "${array#*-}"); do SLURM_ARRAY_TASK_ID=$i SLURM_CPUS_PER_TASK=1 bash -c "$wrap" >&2 || true; done
else
  bash -c "$wrap" >&2
fi
echo $RANDOM
FAKE
chmod +x "$scratch/bin/sbatch"
cat >"$scratch/open.yaml" <<'YAML'
name: open
floor: {min: [-2.5, -1.5], max: [2.5, 1.5]}
start: {x: -1.8, y: 0}
goal: {x: 1.8, y: 0}
planner: {milestones: 60}
expected: {behaviours: [walk]}
YAML
sed 's/^name: open/name: open2/; s/x: -1.8, y: 0/x: -1.8, y: 0.5/' "$scratch/open.yaml" >"$scratch/open2.yaml"
sed 's/^name: open/name: open3/; s/x: 1.8, y: 0/x: 1.8, y: -0.5/' "$scratch/open.yaml" >"$scratch/open3.yaml"
printf 'scenarios:\n  - scene: open.yaml\n  - scene: open2.yaml\n  - scene: open3.yaml\n' >"$scratch/batch.yaml"
PATH="$scratch/bin:$PATH" MOCAPNAV_BATCH_ARGS="--no-render" MOCAPNAV_BIN="$2/mocapnav" \
  "$src/ci/slurm-array.sh" "$scratch/batch.yaml" "$scratch/out" 2
for s in open open2 open3; do
  n=$(ls -d "$scratch"/out/shard-*/"$s" 2>/dev/null | wc -l)
  [[ "$n" == 1 ]] || { echo "FAIL: scenario $s in $n shards"; exit 1; }
done
[[ -f "$scratch/out/index.html" ]] || { echo "FAIL: no merged report"; exit 1; }
rows=$(($(wc -l <"$scratch/out/metrics.csv") - 1))
[[ "$rows" == 3 ]] || { echo "FAIL: merged metrics.csv has $rows rows"; exit 1; }
grep -q 'shard-2/open2/fig_top_view.png' "$scratch/out/index.html" || { echo "FAIL: report links"; exit 1; }
echo "PASS: 3 scenarios in 2 shards, merged into one report"
