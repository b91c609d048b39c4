#!/usr/bin/env bash
# Agents' pre-planning cache across processes (cograsp-agent --cache through
# run_trial.sh --cache, one directory for all agents): two agents with the same
# hand and pre-planner (the primitive grid uses no seed) close the hand once in
# the first run — one computes, the other waits for its file and reads it —, a
# second run with the same cache directory reads every agent's closed grasps
# instead of closing the hand again, and both give the same record, to the last
# digit. Unit: one trial, run twice (domain 97).
#   agent_cache.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$1" scratch="$2"
rm -rf "$scratch" && mkdir -p "$scratch"
cat >"$scratch/cache-trial.yaml" <<YAML
trial:
  id: cache-trial
  object: $root/config/objects/box.yaml
  metric: T3
  method: DE
  seed: 4
  hypotheses: 8
  preplanner: {kind: primitive, density: 0.5}
  agents:
    - {id: a1, hand: $root/config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: $root/config/hands/barrett_bh8_280.yaml}
YAML
run() {  # OUT
  COGRASP_BUILD="$build" timeout 300 bash "$root/launch_scripts/run_trial.sh" --domain 97 \
    --cache "$scratch/cache" --out "$1" "$scratch/cache-trial.yaml" >"$1.table" 2>"$1.log" || {
    echo "agent_cache.sh: run_trial.sh failed for $1:" >&2; cat "$1.log" >&2; exit 1; }
}
run "$scratch/first"
entries=$(ls "$scratch/cache"/closed-*.json 2>/dev/null | wc -l)
[ "$entries" -eq 1 ] ||
  { echo "agent_cache.sh: $entries cache entries for one hand, object and grid (1 expected)" >&2; exit 1; }
readers=0
for id in a1 a2; do
  if grep -q "closed grasps read from $scratch/cache" "$scratch/first/logs/agent-$id.log"; then
    readers=$((readers + 1))
  fi
done
[ "$readers" -eq 1 ] ||
  { echo "agent_cache.sh: in the first run $readers agents read the other's grasps (1 expected)" >&2;
    cat "$scratch/first/logs/agent-a1.log" "$scratch/first/logs/agent-a2.log" >&2; exit 1; }
run "$scratch/second"
for id in a1 a2; do
  grep -q "closed grasps read from $scratch/cache" "$scratch/second/logs/agent-$id.log" ||
    { echo "agent_cache.sh: $id did not read its cache:" >&2;
      cat "$scratch/second/logs/agent-$id.log" >&2; exit 1; }
done
python3 - "$scratch/first/cache-trial/result.json" "$scratch/second/cache-trial/result.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
keys = ["status", "choices", "go", "go_quality", "go_epsilon", "achieved_quality",
        "achieved_epsilon", "pairs_evaluated"]
diff = [k for k in keys if a.get(k) != b.get(k)]
for x, y in zip(a["agents"], b["agents"]):
    for k in ["choice", "score", "hypotheses", "force_closure", "evaluations"]:
        if x[k] != y[k]:
            diff.append(x["id"] + "." + k)
if a["status"] != "ok" or diff:
    sys.exit("agent_cache.sh: records differ in %s (status %s)" % (diff, a["status"]))
print("agent_cache.sh: same record with the cache read back")
PY
