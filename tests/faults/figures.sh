#!/usr/bin/env bash
# Figures of docs/faults.md: trial wall time and observation latency at
# 0/10/30/50 % loss, and the time from a kill to the referee's verdict.
#
#   COGRASP_BUILD=build tests/faults/figures.sh [RUNS] [OUTDIR]
#
# RUNS runs (default 3) of 3 small trials per loss rate; medians over every
# trial of every run. Kill figures: RUNS runs each of a2@plan, a2@turn (a2 a
# Barrett like a1) and referee@turn, lease 2 s.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
runs="${1:-3}"
out="${2:-/tmp/cograsp-fault-figures}"
rm -rf "$out"; mkdir -p "$out"
harness="$root/launch_scripts/fault_trial.sh"

trial() {  # trial ID SEED HAND2
  cat >"$out/$1.yaml" <<EOF
trial:
  id: $1
  object: $root/config/objects/box.yaml
  metric: T3
  method: DE
  ps: 0.5
  seed: $2
  hypotheses: 10
  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 6, rolls: 2}
  monte_carlo_samples: 8
  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}
  timeouts: {discovery: 40, preplan: 30, turn: 40}
  agents:
    - {id: a1, hand: $root/config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: $root/config/hands/$3.yaml}
EOF
  echo "$out/$1.yaml"
}
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

t1="$(trial f1 31 barrett_bh8_280)" t2="$(trial f2 32 barrett_bh8_280)" t3="$(trial f3 33 barrett_bh8_280)"
echo "| loss | trials ok | first trial of a run, with discovery (s) | later trials (s) | median observation latency (ms) | max observation latency (ms) |"
echo "| --- | --- | --- | --- | --- | --- |"
for loss in 0 0.1 0.3 0.5; do
  for r in $(seq 1 "$runs"); do
    bash "$harness" --trial "$t1" --trial "$t2" --trial "$t3" --out "$out/loss$loss-$r" --loss "$loss" \
      >"$out/loss$loss-$r.log" 2>&1
  done
  cat "$out"/loss$loss-*/results.jsonl >"$out/loss$loss.jsonl"
  ok="$(jq -r 'select(.status == "ok") | .trial' "$out/loss$loss.jsonl" | wc -l)"
  total="$(wc -l <"$out/loss$loss.jsonl")"
  first="$(jq -r 'select(.status == "ok" and .trial == "f1") | .seconds' "$out/loss$loss.jsonl" | median)"
  wall="$(jq -r 'select(.status == "ok" and .trial != "f1") | .seconds' "$out/loss$loss.jsonl" | median)"
  lat="$(jq -r 'select(.status == "ok") | .latencies.a2.observation_s * 1000' "$out/loss$loss.jsonl" | median)"
  max="$(jq -r 'select(.status == "ok") | .latencies.a2.observation_s * 1000' "$out/loss$loss.jsonl" | sort -g | tail -1)"
  printf '| %s %% | %s/%s | %.2f | %.2f | %.1f | %.1f |\n' "$(awk -v l="$loss" 'BEGIN { print l * 100 }')" \
    "$ok" "$total" "$first" "$wall" "$lat" "$max"
done

j1="$(trial j1 41 barrett_bh8_280)" j2="$(trial j2 42 barrett_bh8_280)"
echo
echo "| kill | verdict | median time from SIGKILL to the referee's verdict (s) | runs |"
echo "| --- | --- | --- | --- |"
for kill in a2@plan a2@turn referee@turn; do
  for r in $(seq 1 "$runs"); do
    bash "$harness" --trial "$j1" --trial "$j2" --out "$out/kill-$kill-$r" --kill "$kill" --restart \
      --at-trial j2 >"$out/kill-$kill-$r.log" 2>&1
  done
  secs="$(cat "$out"/kill-$kill-*.log | sed -n 's/.*VERDICT[^0-9]* \([0-9.]*\) s after the kill.*/\1/p' | median)"
  verdict="$(cat "$out"/kill-$kill-*.log | sed -n 's/.*VERDICT.*after the kill: trial j2: \([a-z]*\).*/\1/p' | sort | uniq -c | xargs)"
  echo "| $kill | $verdict | $secs | $runs |"
done
