#!/usr/bin/env bash
# Runs trials over DDS: one referee and one cograsp-agent process per agent, on a
# fresh domain; waits; prints a short table; leaves no process behind (Ctrl-C too).
#
#   launch_scripts/run_trial.sh TRIAL.yaml [OUT]
#   launch_scripts/run_trial.sh [--out OUT] [--transport default|udp] [--domain D]
#                               [--lease S] TRIAL.yaml [TRIAL.yaml ...]
#
# Results: OUT/<trial id>/result.json and one line per trial in OUT/results.jsonl
# (default OUT: results/). Exit code: the referee's (0 ok, 2 bad input, 3 aborted).
# Environment: COGRASP_BUILD (build tree, default build/), COGRASP_DOMAIN.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${COGRASP_BUILD:-$root/build}"
out="" transport="default" domain="${COGRASP_DOMAIN:-}" lease="2" trials=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --lease) lease="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "run_trial.sh: unknown option $1" >&2; exit 2 ;;
    *) trials+=("$1"); shift ;;
  esac
done
if [ ${#trials[@]} -eq 0 ]; then echo "run_trial.sh: no trial file given" >&2; exit 2; fi
# The two-argument form: TRIAL.yaml OUT (OUT is not a YAML file).
if [ -z "$out" ] && [ ${#trials[@]} -eq 2 ] && [[ "${trials[1]}" != *.yaml && "${trials[1]}" != *.yml ]]; then
  out="${trials[1]}"; trials=("${trials[0]}")
fi
out="${out:-$root/results}"
[ -n "$domain" ] || domain=$(( 20 + $$ % 100 ))

if [ ! -x "$build/agent/cograsp-agent" ] || [ ! -x "$build/observer/cograsp-referee" ]; then
  echo "run_trial.sh: building first (launch_scripts/setup.sh)" >&2
  bash "$root/launch_scripts/setup.sh" || exit 1
fi
agent_bin="$build/agent/cograsp-agent"
referee_bin="$build/observer/cograsp-referee"

# The agents the trials name (id and hand), each once.
agents="$("$referee_bin" --print-agents --trial "${trials[@]}" | sort -u)" || exit 2
if [ "$(echo "$agents" | awk '{print $1}' | uniq -d | head -1)" != "" ]; then
  echo "run_trial.sh: an agent id runs different hands in these trials; run them separately" >&2
  exit 2
fi

mkdir -p "$out/logs"
pids=()
cleanup() {
  trap - EXIT INT TERM
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 1 50); do
    alive=0; for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break; sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
}
trap cleanup EXIT
trap 'echo "run_trial.sh: interrupted" >&2; exit 130' INT TERM

echo "run_trial.sh: domain $domain, transport $transport, ${#trials[@]} trial(s), results in $out" >&2
while read -r id hand; do
  [ -n "$id" ] || continue
  "$agent_bin" --id "$id" --hand "$hand" --domain "$domain" --transport "$transport" \
    --lease "$lease" >"$out/logs/agent-$id.log" 2>&1 &
  pids+=($!)
done <<<"$agents"
"$referee_bin" --trial "${trials[@]}" --results "$out" --domain "$domain" \
  --transport "$transport" --lease "$lease" 2> >(tee "$out/logs/referee.log" >&2) &
referee=$!
pids+=($referee)
wait "$referee"
code=$?
exit $code
