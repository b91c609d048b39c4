#!/usr/bin/env bash
# End-to-end: launch_scripts/run_experiments.sh --in-process on small.yaml, then
# checks the report, the counts, achieved <= GO in every trial, and that a
# second run evaluates no new trial; then a torn last line is tolerated.
#   end_to_end.sh BUILD_DIR OUT_DIR
set -euo pipefail
build="$1" out="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
config="$root/tests/experiment/small.yaml"
rm -rf "$out"
fail() { echo "end_to_end: FAIL: $*" >&2; exit 1; }

COGRASP_BUILD="$build" bash "$root/launch_scripts/run_experiments.sh" "$config" "$out" --in-process --jobs 2 \
  2> "$out.log1" || { cat "$out.log1" >&2; fail "first run"; }
report="$out/report.md"
[ -f "$report" ] || fail "no report"
for heading in "## Table I" "### Table II" "### Table III" "## Table IV" "## Paired sign tests" \
               "## Fig. 5" "## Comparison with the paper" "### Tables II and III" \
               "**Table II: box / T3**" "**Table III: box / T5**" "## Sweeps"; do
  grep -qF "$heading" "$report" || fail "report lacks '$heading'"
done
for f in figures/table4_box.png figures/heatmap_box_T3.png scenes/box_T3.glb figures/sweep_noise.png; do
  [ -s "$out/$f" ] || fail "missing $f"
done
grep -q "^| box | T3 |" "$report" || fail "comparison table lacks box/T3"
# Counts: 3 metrics x 3 methods x 2 reps + 2 values x 2 methods x 2 reps = 26.
expected=26
[ "$(wc -l < "$out/trials/index.jsonl")" -eq $expected ] || fail "index has $(wc -l < "$out/trials/index.jsonl") trials"
[ "$(wc -l < "$out/results.jsonl")" -eq $expected ] || fail "results.jsonl has $(wc -l < "$out/results.jsonl") lines"
grep -qF "$expected of $expected planned trials have an ok record" "$report" || fail "report counts"
python3 "$root/tests/support/validate_records.py" "$root/docs/schema/trial_record.schema.json" \
  "$out/results.jsonl" || fail "records do not follow docs/schema/trial_record.schema.json"
python3 - "$out/results.jsonl" <<'PY' || fail "record checks"
import json, sys
n = 0
for line in open(sys.argv[1]):
    r = json.loads(line)
    assert r["status"] == "ok", r
    assert r["achieved_quality"] <= r["go_quality"] + 1e-12, r["trial"]
    if r["metric"] == "NTS":
        assert set(r["task_qualities"]) == {"T1", "T2", "T3", "T4", "T5", "T6"}, r["trial"]
    n += 1
assert n == 26, n
PY
# Shards: three independent in-process shards, then one --report-only call,
# give the same records as the single run (every value, trial by trial).
sharded="$out-sharded"
rm -rf "$sharded"
for k in 1 2 3; do
  COGRASP_BUILD="$build" bash "$root/launch_scripts/run_experiments.sh" "$config" "$sharded" --in-process \
    --jobs 2 --shard "$k/3" 2> "$out.shard$k.log" || { cat "$out.shard$k.log" >&2; fail "shard $k/3"; }
  [ -s "$sharded/shards/$k-of-3/results.jsonl" ] || fail "shard $k/3 wrote no results"
done
[ ! -e "$sharded/report.md" ] || fail "a shard wrote the report"
COGRASP_BUILD="$build" bash "$root/launch_scripts/run_experiments.sh" "$config" "$sharded" --report-only \
  --no-heatmaps 2> "$out.merge.log" || { cat "$out.merge.log" >&2; fail "--report-only"; }
grep -qF "$expected of $expected planned trials have an ok record" "$sharded/report.md" || fail "sharded report counts"
python3 - "$out/results.jsonl" "$sharded/results.jsonl" <<'PY' || fail "sharded records differ"
import json, sys
def load(p):
    return {r["trial"]: r for r in map(json.loads, open(p))}
one, many = load(sys.argv[1]), load(sys.argv[2])
assert one.keys() == many.keys(), sorted(one.keys() ^ many.keys())
for t, r in one.items():
    for k in ("choices", "go", "go_quality", "achieved_quality", "achieved_epsilon", "task_qualities", "agents"):
        a, b = r.get(k), many[t].get(k)
        if k == "agents":  # timings differ; the grasps and decisions must not
            a = [{x: v for x, v in g.items() if "seconds" not in x} for g in a]
            b = [{x: v for x, v in g.items() if "seconds" not in x} for g in b]
        assert a == b, (t, k)
PY
set +e
bash "$root/launch_scripts/run_experiments.sh" "$config" "$sharded" --in-process --shard 4/3 2> "$out.err0"
code=$?
set -e
[ $code -eq 2 ] || fail "--shard 4/3 exit code $code"
grep -qF "'4/3' is not K/N with 1 <= K <= N" "$out.err0" || fail "--shard 4/3 message: $(cat "$out.err0")"
"$build/common/experiment/cograsp-experiment" run "$config" "$sharded" --shard 1/3 > "$out.run4" 2> /dev/null
grep -q '"run": 0' "$out.run4" || fail "a merged shard re-ran trials: $(cat "$out.run4")"
# Resume: nothing new.
COGRASP_BUILD="$build" "$build/common/experiment/cograsp-experiment" run "$config" "$out" > "$out.run2" 2> "$out.log2"
grep -q '"run": 0' "$out.run2" || fail "second run evaluated trials: $(cat "$out.run2")"
grep -q '"skipped": 26' "$out.run2" || fail "second run did not skip 26"
# A torn last line: dropped with a warning, that trial is run again, no other.
head -c -40 "$out/results.jsonl" > "$out/torn.jsonl" && mv "$out/torn.jsonl" "$out/results.jsonl"
"$build/common/experiment/cograsp-experiment" run "$config" "$out" > "$out.run3" 2> "$out.log3"
grep -q "not a complete record" "$out.log3" || fail "no warning about the torn line"
grep -q '"run": 1' "$out.run3" || fail "torn line: $(cat "$out.run3")"
python3 -c "
import json,sys
ids=[json.loads(l)['trial'] for l in open('$out/results.jsonl') if l.strip().endswith('}')]
assert len(set(ids))==26, len(set(ids))" || fail "after the torn line"
# Bad input: exit 2 with a one-line message naming file and key.
sed 's/^  name: small$/  name: small\n  colour: red/' "$config" > "$out/bad.yaml"
set +e
"$build/common/experiment/cograsp-experiment" expand "$out/bad.yaml" "$out/badout" 2> "$out.err"
code=$?
set -e
[ $code -eq 2 ] || fail "bad YAML exit code $code"
grep -q "bad.yaml: experiment.colour: unknown key" "$out.err" || fail "bad YAML message: $(cat "$out.err")"
# A bad reference file: the report stops before drawing anything, exit 2, one line naming
# the file and the field.
printf 'table1: {box: {T3: many}}\n' > "$out/badref_reference.yaml"
sed "s|^  reference: .*|  reference: $out/badref_reference.yaml|" "$config" > "$out/badref.yaml"
set +e
"$build/common/experiment/cograsp-experiment" report "$out/badref.yaml" "$out" --no-heatmaps 2> "$out.err2"
code=$?
set -e
[ $code -eq 2 ] || fail "bad reference exit code $code: $(cat "$out.err2")"
[ "$(grep -c . "$out.err2")" -eq 1 ] || fail "bad reference message is not one line: $(cat "$out.err2")"
grep -qF "badref_reference.yaml: table1.box.T3: cannot read 'many': not a number" "$out.err2" \
  || fail "bad reference message: $(cat "$out.err2")"
echo "end_to_end: ok" >&2
