#!/usr/bin/env bash
# The records cograsp-plan writes (result.json, an --append line) follow
# docs/schema/trial_record.schema.json; a record without its attempt does not.
#   record_schema.sh COGRASP_PLAN OUT_DIR
set -euo pipefail
plan="$1" out="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
schema="$root/docs/schema/trial_record.schema.json"
validate="$root/tests/support/validate_records.py"
rm -rf "$out"; mkdir -p "$out"
sed -e "s#config/#$root/config/#" -e 's/^  hypotheses: .*/  hypotheses: 8/' \
  "$root/config/trials/box-NTS-DI.yaml" > "$out/nts.yaml"
"$plan" --trial "$out/nts.yaml" --out "$out/nts" --append "$out/results.jsonl" >/dev/null 2>"$out/plan.log"
python3 "$validate" "$schema" "$out/nts/result.json" "$out/results.jsonl"
python3 - "$out/nts/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["schema_version"] == 2 and r["attempt"] == 1, r
assert len(r["task_qualities"]) == 6, r["task_qualities"]
# Per agent: force-closure hypotheses kept and their fraction (issue 11 item 1).
for a in r["agents"]:
    assert 0 <= a["force_closure"] <= a["hypotheses"] == 8, a
    assert abs(a["force_closure_fraction"] - a["force_closure"] / a["hypotheses"]) < 1e-12, a
    assert 2 * a["force_closure"] >= a["hypotheses"], a
assert r["placement"] == {"yaw_deg": 0.0, "offset_m": [0.0, 0.0, 0.0]}, r["placement"]
PY
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); r["agents"][0]["force_closure_fraction"]=1.5; print(json.dumps(r))' \
  "$out/nts/result.json" > "$out/bad_fraction.jsonl"
if python3 "$validate" "$schema" "$out/bad_fraction.jsonl" >/dev/null; then
  echo "record_schema: a force-closure fraction of 1.5 passed" >&2; exit 1
fi
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); del r["attempt"]; print(json.dumps(r))' \
  "$out/nts/result.json" > "$out/no_attempt.jsonl"
if python3 "$validate" "$schema" "$out/no_attempt.jsonl" >/dev/null; then
  echo "record_schema: a record without attempt passed" >&2; exit 1
fi
echo '{"schema_version": 2, "trial": "x", "attempt": 2, "status": "aborted", "reason": "agent a2 lost"}' \
  > "$out/aborted.jsonl"
python3 "$validate" "$schema" "$out/aborted.jsonl"
echo "record_schema: ok"
