#!/usr/bin/env bash
# Runs trials over DDS: one referee and one cograsp-agent process per agent, on a
# fresh domain; waits; prints a short table; leaves no process behind (Ctrl-C too).
#
#   launch_scripts/run_trial.sh TRIAL.yaml [OUT]
#   launch_scripts/run_trial.sh [--out OUT] [--transport default|udp] [--domain D]
#                               [--lease S] [--security KEYSTORE] [--cache DIR]
#                               TRIAL.yaml [TRIAL.yaml ...]
#
# --cache DIR: the agents keep their closed grasps in DIR (cograsp-agent --cache),
# so a later call with the same DIR does not pre-plan them again. An entry is keyed
# by object, hand, pre-planner and seed: agents with the same hand and seed close
# it once (one computes, the others wait for its file), others never share one.
#
# --security KEYSTORE: DDS Security (docs/security.md); the keystore, or the
# enclaves it lacks for the referee and the trials' agents, are made first
# (launch_scripts/make_keystore.sh). Default: $COGRASP_SECURITY_KEYSTORE.
#
# Results: OUT/<trial id>/result.json and one line per trial in OUT/results.jsonl
# (default OUT: results/), and each trial's replay page OUT/<trial id>/replay.html
# (ok and aborted trials; its path is printed at the end, "replay: PATH").
# Exit code: the referee's (0 ok, 2 bad input, 3 aborted).
# Environment: COGRASP_BUILD (build tree, default build/), COGRASP_DOMAIN.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${COGRASP_BUILD:-$root/build}"
out="" transport="default" domain="${COGRASP_DOMAIN:-}" lease="2" trials=()
keystore="${COGRASP_SECURITY_KEYSTORE:-}" cache=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --lease) lease="$2"; shift 2 ;;
    --security) keystore="$2"; shift 2 ;;
    --cache) cache="$2"; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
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

security=()
if [ -n "$keystore" ]; then
  names=$("$referee_bin" --print-agents --trial "${trials[@]}") || exit 2
  # shellcheck disable=SC2046  # one word per agent id
  bash "$root/launch_scripts/make_keystore.sh" "$keystore" referee \
    $(awk '{print $1}' <<<"$names" | sort -u) || exit 2
  security=(--security "$keystore")
fi

mkdir -p "$out/logs"
# The replay pages of this run are those written after this stamp (one per run;
# runs sharing OUT at the same time also list each other's pages).
stamp=$(mktemp "$out/logs/.run_trial.XXXXXX")
pids=()
# SIGTERM to every child, then wait for them: a child still alive after 5 s gets
# SIGKILL (from a timer, so that the wait ends as soon as the last child exits).
cleanup() {
  trap - EXIT INT TERM
  rm -f "$stamp"
  [ ${#pids[@]} -gt 0 ] || return 0
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  ( nap=""
    trap '[ -z "$nap" ] || kill "$nap" 2>/dev/null; exit 0' TERM
    sleep 5 & nap=$!; wait "$nap"
    for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done ) &
  local timer=$!
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  kill "$timer" 2>/dev/null
  wait 2>/dev/null
}
trap cleanup EXIT
trap 'echo "run_trial.sh: interrupted" >&2; exit 130' INT TERM

echo "run_trial.sh: domain $domain, transport $transport${keystore:+, security $keystore}, ${#trials[@]} trial(s), results in $out" >&2
# The referee first: it prints the agents the trials name (id and hand; an
# empty line ends the list), then joins the domain and loads the trials while
# the agents start; it announces a trial once all its agents are there. The
# rest of its stdout (the summary table) is passed on.
coproc referee_io { exec "$referee_bin" --agents-first --trial "${trials[@]}" --results "$out" \
  --domain "$domain" --transport "$transport" --lease "$lease" "${security[@]}" </dev/null \
  2> >(tee "$out/logs/referee.log" >&2); }
referee=$referee_io_PID
pids+=($referee)
exec {from_referee}<&"${referee_io[0]}"  # a copy that children may inherit (cat)
agents=""
while IFS= read -r line <&"$from_referee" && [ -n "$line" ]; do agents+="$line"$'\n'; done
cat <&"$from_referee" &
table=$!
exec {from_referee}<&-
if [ -z "$agents" ]; then  # a bad trial file: the referee said why.
  wait "$referee"; code=$?; wait "$table"
  exit $(( code == 0 ? 2 : code ))
fi
# One agent process per id; an id must run the same hand in every trial.
declare -A hand_of=()
ids=()
while read -r id hand; do
  [ -n "$id" ] || continue
  if [ -n "${hand_of[$id]+set}" ]; then
    [ "${hand_of[$id]}" = "$hand" ] && continue
    echo "run_trial.sh: agent $id runs different hands in these trials; run them separately" >&2
    exit 2
  fi
  hand_of[$id]="$hand"
  ids+=("$id")
done <<<"$agents"
for id in "${ids[@]}"; do
  agent_cache=()
  [ -z "$cache" ] || agent_cache=(--cache "$cache")
  "$agent_bin" --id "$id" --hand "${hand_of[$id]}" --domain "$domain" --transport "$transport" \
    --lease "$lease" "${security[@]}" "${agent_cache[@]}" >"$out/logs/agent-$id.log" 2>&1 &
  pids+=($!)
done
wait "$referee"
code=$?
wait "$table"
# The replay page of every trial this run recorded (the referee writes it after
# result.json; without the viewer in the build there is none, and it says so).
find "$out" -mindepth 2 -maxdepth 2 -name replay.html -newer "$stamp" 2>/dev/null | sort |
  while IFS= read -r page; do echo "replay: $page"; done
exit $code
