#!/usr/bin/env bash
# Behaviour unchanged? Runs two mocapnav binaries (say, a build of main and one of a change) on
# every single scene in scenes/, the hands-and-knees crawl with --with-extra, and N generated
# scenes (default 14 of seed 3: 12 motions and 2 refusals), without rendering, and compares:
#   motion.bvh byte for byte (cmp); every JSON output with its timings, paths, revision and
#   fingerprint taken out; the batch's outcome lines.
#   tools/same_motions.sh OLD_BIN NEW_BIN [WORK_DIR [N]]
set -euo pipefail
old=$1 new=$2 work=${3:-/tmp/same_motions} count=${4:-14}
here=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work"
"$new" scenes generate --family all --count "$count" --seed 3 -o "$work/generated" >/dev/null
run() {  # BIN OUT
    for s in "$here"/scenes/*.yaml; do
        grep -q '^scenarios:' "$s" && continue  # batch files
        "$1" run "$s" -o "$2/$(basename "$s" .yaml)" --no-render --figures none >/dev/null 2>&1 || true
    done
    "$1" run "$here/scenes/crawl-on-hands.yaml" -o "$2/crawl-on-hands-extra" --with-extra \
        --no-render --figures none >/dev/null 2>&1 || true
    "$1" batch "$work/generated/batch.yaml" -o "$2/generated" --no-render --figures none \
        2>"$2/batch.err" >/dev/null || true
}
run "$old" "$work/old"
run "$new" "$work/new"
strip='import json,re,sys
def s(o):
    if isinstance(o,dict): return {k:s(v) for k,v in o.items() if not re.search(r"(_s|_ms.*|_utc|seconds|_per_s|_us)$",k) and k not in ("timings","host","threads","repro","output","inputs_fingerprint","git_revision","targets")}
    if isinstance(o,list): return [s(v) for v in o]
    return o
print(json.dumps(s(json.load(open(sys.argv[1]))),indent=1,sort_keys=True))'
motions=0 differ=0
cd "$work/old"
for f in $(find . -name motion.bvh | sort); do
    motions=$((motions + 1))
    cmp -s "$f" "../new/$f" || { echo "differs: $f"; differ=$((differ + 1)); }
done
for f in $(find . -name '*.json' | sort); do
    [[ -f ../new/$f ]] || { echo "missing: $f"; differ=$((differ + 1)); continue; }
    diff -q <(python3 -c "$strip" "$f") <(python3 -c "$strip" "../new/$f") >/dev/null ||
        { echo "differs: $f"; differ=$((differ + 1)); }
done
diff -q <(sed 's/([0-9.]* s)//' batch.err | sort) <(sed 's/([0-9.]* s)//' ../new/batch.err | sort) \
    >/dev/null || { echo "differs: the batch's outcomes"; differ=$((differ + 1)); }
echo "$motions motions compared byte for byte, JSON outputs and batch outcomes too: $differ differ"
[[ $differ -eq 0 ]]
