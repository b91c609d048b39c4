#!/usr/bin/env bash
# Runs trials over DDS with the referee and every agent on its own "host" (a
# network namespace), and injects network faults while they run (docs/faults.md).
#
#   launch_scripts/fault_trial.sh --trial T.yaml [--trial T2.yaml ...] --out DIR
#       [--loss P] [--loss-out HOST:P] [--loss-in HOST:P]
#       [--bandwidth HOST[:in|:out]:RATE] [--partition HOST:DUR[@AFTER]]
#       [--kill HOST@plan|HOST@turn|HOST@SECONDS] [--restart] [--at-trial ID]
#       [--lease S] [--profile XML] [--timeout S] [--keep] [--security KEYSTORE]
#   launch_scripts/fault_trial.sh --cleanup      (remove leftovers of killed runs)
#
# HOST is "referee" or an agent id. P is a drop probability 0..1 for UDP
# datagrams; --loss P drops P of every host's outgoing datagrams (so each
# packet between two hosts crosses exactly one lossy point). RATE: tc syntax
# (1mbit, 200kbit); without :in/:out both directions. DUR, AFTER, SECONDS: s.
# --partition, --kill and --restart act in the trial --at-trial (default: the
# first), timed from its announcement; --kill HOST@plan kills when HOST (or,
# for the referee, the first agent) starts pre-planning; HOST@turn once the
# agent before HOST has executed (HOST is then in its turn: it waits for that
# agent's observation, which HOST is made to drop until the kill; see "hold"
# below); referee@turn likewise with the second agent as HOST.
# --restart restarts a killed agent once the referee has judged that trial,
# a killed referee at once. Results: DIR/<trial>/result.json, DIR/results.jsonl,
# logs in DIR/logs. Exit code: the (last) referee's; 124 on --timeout;
# 2 bad usage; 77 when not root or network namespaces are unavailable.
# --security KEYSTORE: DDS Security (docs/security.md), the keystore made or
# extended for the trials' agents first.
# Environment: COGRASP_BUILD (build tree, default build/), COGRASP_SECURITY_KEYSTORE.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=lib/netns.sh
source "$root/launch_scripts/lib/netns.sh"
build="${COGRASP_BUILD:-$root/build}"

t_start="$(date +%s.%N)"
say() { echo "[fault $(awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%6.2f", b - a }')s] $*" >&2; }
die() { echo "fault_trial.sh: $*" >&2; exit 2; }

trials=() out="" loss="" loss_out=() loss_in=() bandwidth=() partition="" kill_spec=""
restart=0 at_trial="" lease=2 profile="$root/config/dds/udp_faults.xml" timeout=900 keep=0
keystore="${COGRASP_SECURITY_KEYSTORE:-}"
while [ $# -gt 0 ]; do
  case "$1" in
    --trial) trials+=("$2"); shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --loss) loss="$2"; shift 2 ;;
    --loss-out) loss_out+=("$2"); shift 2 ;;
    --loss-in) loss_in+=("$2"); shift 2 ;;
    --bandwidth) bandwidth+=("$2"); shift 2 ;;
    --partition) partition="$2"; shift 2 ;;
    --kill) kill_spec="$2"; shift 2 ;;
    --restart) restart=1; shift ;;
    --at-trial) at_trial="$2"; shift 2 ;;
    --lease) lease="$2"; shift 2 ;;
    --profile) profile="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    --security) keystore="$2"; shift 2 ;;
    --cleanup) CG_PREFIX=cg$$; cg_cleanup_stale; exit 0 ;;
    -h|--help) sed -n '2,28p' "$0"; exit 0 ;;
    *) die "unknown argument $1 (see --help)" ;;
  esac
done
[ ${#trials[@]} -gt 0 ] || die "no --trial given"
[ -n "$out" ] || die "no --out given"
is_rate() { awk -v r="$1" 'BEGIN { exit !(r ~ /^[0-9]*\.?[0-9]+$/ && r + 0 <= 1) }'; }
is_seconds() { [[ "$1" =~ ^[0-9]*\.?[0-9]+$ ]]; }
[ -z "$loss" ] || is_rate "$loss" || die "--loss: expected a probability 0..1, got '$loss'"

why="$(cg_available)" || { echo "fault_trial.sh: SKIP: $why (needs root and ip netns)" >&2; exit 77; }
agent_bin="$build/agent/cograsp-agent"
referee_bin="$build/observer/cograsp-referee"
[ -x "$agent_bin" ] && [ -x "$referee_bin" ] || die "no cograsp-agent/cograsp-referee in $build (set COGRASP_BUILD)"
[ -f "$profile" ] || die "--profile: $profile: no such file"

# Agents the trials name: "id hand" lines, one per id.
agent_lines="$("$referee_bin" --print-agents --trial "${trials[@]}" | sort -u)" || exit 2
security=()
if [ -n "$keystore" ]; then
  # shellcheck disable=SC2046  # one word per agent id
  bash "$root/launch_scripts/make_keystore.sh" "$keystore" referee \
    $(awk '{print $1}' <<<"$agent_lines" | sort -u) || exit 2
  security=(--security "$keystore")
fi
[ -z "$(echo "$agent_lines" | awk '{print $1}' | uniq -d)" ] ||
  die "an agent id runs different hands in these trials; run them separately"
agent_ids=()
declare -A hand_of
while read -r id hand; do
  [ -n "$id" ] || continue
  [[ "$id" =~ ^[A-Za-z0-9_.]{1,24}$ ]] || die "agent id '$id': only letters, digits, _ and . here"
  [ "$id" != referee ] && [ "$id" != br ] || die "agent id '$id' clashes with a host name"
  agent_ids+=("$id"); hand_of[$id]="$hand"
done <<<"$agent_lines"
# Agents in turn order of the first trial (for HOST@turn).
trial_order=($(awk '/^ *- *\{ *id:/ { sub(/.*id: */, ""); sub(/[ ,}].*/, ""); print }' "${trials[0]}"))
if [ -z "$at_trial" ]; then
  at_trial="$(awk '/^ *id:/ { print $2; exit }' "${trials[0]}")"
else
  for t in "${trials[@]}"; do grep -Eq "^ *id: *$at_trial *(#.*)?$" "$t" && trial_order=($(awk '/^ *- *\{ *id:/ { sub(/.*id: */, ""); sub(/[ ,}].*/, ""); print }' "$t")); done
fi
# Trial ids in run order; the one before --at-trial.
trial_ids=() prev_trial=""
for t in "${trials[@]}"; do trial_ids+=("$(awk '/^ *id:/ { print $2; exit }' "$t")"); done
for k in "${!trial_ids[@]}"; do
  [ "${trial_ids[$k]}" = "$at_trial" ] && [ "$k" -gt 0 ] && prev_trial="${trial_ids[$((k - 1))]}"
done
[[ " ${trial_ids[*]} " == *" $at_trial "* ]] || die "--at-trial: no trial '$at_trial' among the --trial files"
known_host() { [ "$1" = referee ] || [[ " ${agent_ids[*]} " == *" $1 "* ]]; }

# Parse the fault specifications before anything is created.
part_host="" part_dur="" part_after=0
if [ -n "$partition" ]; then
  [[ "$partition" =~ ^([^:]+):([0-9.]+)s?(@([0-9.]+)s?)?$ ]] || die "--partition: expected HOST:DUR[@AFTER], got '$partition'"
  part_host="${BASH_REMATCH[1]}" part_dur="${BASH_REMATCH[2]}" part_after="${BASH_REMATCH[4]:-0}"
  known_host "$part_host" || die "--partition: unknown host '$part_host'"
fi
kill_host="" kill_when=""
if [ -n "$kill_spec" ]; then
  [[ "$kill_spec" =~ ^([^@]+)@(plan|turn|[0-9.]+s?)$ ]] || die "--kill: expected HOST@plan|HOST@turn|HOST@SECONDS, got '$kill_spec'"
  kill_host="${BASH_REMATCH[1]}" kill_when="${BASH_REMATCH[2]%s}"
  known_host "$kill_host" || die "--kill: unknown host '$kill_host'"
fi
for spec in "${loss_out[@]}" "${loss_in[@]}"; do
  [[ "$spec" =~ ^([^:]+):(.+)$ ]] && known_host "${BASH_REMATCH[1]}" && is_rate "${BASH_REMATCH[2]}" ||
    die "--loss-in/--loss-out: expected HOST:P, got '$spec'"
done
for spec in "${bandwidth[@]}"; do
  [[ "$spec" =~ ^([^:]+)(:(in|out))?:([0-9.]+[a-zA-Z]*)$ ]] && known_host "${BASH_REMATCH[1]}" ||
    die "--bandwidth: expected HOST[:in|:out]:RATE, got '$spec'"
done

mkdir -p "$out/logs" || die "--out: cannot create $out"
logs="$out/logs"
rm -f "$logs/kill.time" "$logs/hold.on"
CG_PREFIX="cg$$"
cg_cleanup_stale
pids=()
teardown() {
  trap - EXIT INT TERM
  local p
  for p in $(jobs -p) "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 1 30); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break; sleep 0.1
  done
  if [ $keep -eq 1 ]; then say "--keep: namespaces $CG_PREFIX-* left for inspection"; return; fi
  cg_net_destroy
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
}
trap teardown EXIT
trap 'say "interrupted"; exit 130' INT TERM

# Bash reports every SIGKILLed child ("line N: PID Killed ip netns exec ...");
# the run prints its own KILL line, so those reports are filtered out.
exec 2> >(grep --line-buffered -v '^.*line [0-9]*: *[0-9]* Killed ' >&2)
hosts=(referee "${agent_ids[@]}")
say "run $CG_PREFIX: ${#trials[@]} trial(s), hosts: ${hosts[*]}, lease $lease s, profile $(basename "$profile")${keystore:+, DDS Security with keystore $keystore}"
cg_net_create "${hosts[@]}" || die "cannot create the namespaces"
if [ -n "$loss" ]; then for h in "${hosts[@]}"; do cg_loss "$h" out "$loss"; done; fi
for spec in "${loss_out[@]}"; do cg_loss "${spec%%:*}" out "${spec#*:}"; done
for spec in "${loss_in[@]}"; do cg_loss "${spec%%:*}" in "${spec#*:}"; done
for spec in "${bandwidth[@]}"; do
  [[ "$spec" =~ ^([^:]+)(:(in|out))?:(.+)$ ]]
  h="${BASH_REMATCH[1]}" d="${BASH_REMATCH[3]}" r="${BASH_REMATCH[4]}"
  if [ -z "$d" ] || [ "$d" = out ]; then cg_bandwidth "$h" out "$r" || die "tbf failed"; fi
  if [ -z "$d" ] || [ "$d" = in ]; then cg_bandwidth "$h" in "$r" || die "tbf failed"; fi
done

domain=0
declare -A pid_of
start_agent() {
  local id="$1"
  ip netns exec "$(cg_ns "$id")" env FASTRTPS_DEFAULT_PROFILES_FILE="$profile" \
    "$agent_bin" --id "$id" --hand "${hand_of[$id]}" --domain $domain --transport udp \
    --lease "$lease" "${security[@]}" >>"$logs/agent-$id.log" 2>&1 &
  pid_of[$id]=$!; pids+=($!)
  say "started agent $id (pid $!) on host $(cg_ns "$id")"
}
start_referee() {
  ip netns exec "$(cg_ns referee)" env FASTRTPS_DEFAULT_PROFILES_FILE="$profile" \
    "$referee_bin" --trial "${trials[@]}" --results "$out" --domain $domain --transport udp \
    --lease "$lease" "${security[@]}" >>"$logs/referee.out" 2>>"$logs/referee.log" &
  pid_of[referee]=$!; pids+=($!)
  say "started referee (pid $!) on host $(cg_ns referee)"
}
for id in "${agent_ids[@]}"; do start_agent "$id"; done
start_referee

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
log_of() { if [ "$1" = referee ]; then echo "$logs/referee.log"; else echo "$logs/agent-$1.log"; fi; }
has() { grep -qF -- "$2" "$(log_of "$1")" 2>/dev/null; }
# --kill HOST@turn and referee@turn: the victim's turn (for the referee: the
# second agent's) starts when the agent before it has executed, and lasts a few
# milliseconds, too short to hit from outside. So from the end of the trial
# before, it drops every user-data datagram from the agent before it ("hold";
# discovery still passes, see cg_hold): the observation it needs cannot
# arrive, its turn lasts until the kill, and the hold is lifted right after the kill.
hold_host="" hold_from=""
if [ "$kill_when" = turn ]; then
  if [ "$kill_host" = referee ]; then hold_host="${trial_order[1]}"; else hold_host="$kill_host"; fi
  for k in "${!trial_order[@]}"; do
    [ "${trial_order[$k]}" = "$hold_host" ] && [ "$k" -gt 0 ] && hold_from="${trial_order[$((k - 1))]}"
  done
  [ -n "$hold_from" ] || die "--kill $kill_spec: ${hold_host} plays first in $at_trial; its turn starts as soon as the team is ready: give HOST@SECONDS"
fi
# The log line that triggers --kill HOST@plan|turn: FILE and TEXT.
kill_trigger_file() {
  if [ "$kill_when" = plan ]; then
    if [ "$kill_host" = referee ]; then log_of "${trial_order[0]}"; else log_of "$kill_host"; fi
  else log_of "$hold_from"; fi
}
kill_trigger_text() {
  if [ "$kill_when" = plan ]; then echo "trial $at_trial: pre-planning"
  else echo "trial $at_trial: executed hypothesis"; fi
}
# The agents that have executed in trial $at_trial (space-separated).
executed_now() {
  local id list=""
  for id in "${trial_order[@]}"; do has "$id" "trial $at_trial: executed hypothesis" && list="$list $id"; done
  echo "${list# }"
}
# SIGKILLs $1 the moment TEXT appears in FILE (tail -F: inotify, milliseconds;
# the polling loop below is far too slow for phases of a few 100 ms), and
# writes the time of the kill to $logs/kill.time.
watch_and_kill() {
  local file pid="$1" text
  file="$(kill_trigger_file)" text="$(kill_trigger_text)"
  ( set +o pipefail  # tail ends by SIGPIPE once grep has matched.
    touch "$file"
    tail -n +1 -F --pid="$pid" "$file" 2>/dev/null | grep -m1 -qF -- "$text" &&
      kill -KILL "$pid" 2>/dev/null && { now; executed_now; } >"$logs/kill.time" ) &
}
verdict_line() { grep -E "trial $at_trial: (ok|aborted)" "$logs/referee.log" 2>/dev/null | tail -1; }

if [ -n "$kill_host" ] && ! is_seconds "$kill_when"; then watch_and_kill "${pid_of[$kill_host]}"; fi
if [ -n "$hold_host" ]; then
  # Armed before the trial starts (when the one before has its verdict): its
  # pre-planning may take only milliseconds (the agents' pre-planning cache).
  ( set +o pipefail
    if [ -n "$prev_trial" ]; then
      tail -n +1 -F --pid=$$ "$logs/referee.log" 2>/dev/null | grep -m1 -qE "trial $prev_trial: (ok|aborted)"
    fi
    cg_hold "$hold_host" "$hold_from" && touch "$logs/hold.on"
    say "HOLD: $hold_host drops every user-data datagram from $hold_from (its turn in $at_trial waits for that observation)" ) &
fi
t_run="$(now)" t_announced="" part_state=none kill_state=none t_kill="" verdicts_before=0 code=""
[ -n "$part_host" ] || part_state=done
[ -n "$kill_host" ] || kill_state=done
while :; do
  if ! kill -0 "${pid_of[referee]}" 2>/dev/null; then
    # A referee killed by the watcher is handled (and maybe restarted) below.
    if [ "$kill_host" != referee ] || [ "$kill_state" != none ] || [ ! -s "$logs/kill.time" ]; then
      wait "${pid_of[referee]}" 2>/dev/null; code=$?
      break
    fi
  fi
  if [ -z "$t_announced" ] && grep -qF "trial $at_trial: announced" "$logs/referee.log" 2>/dev/null; then
    t_announced="$(now)"
    { [ "$part_state" = none ] || [ "$kill_state" = none ]; } && say "trial $at_trial announced: faults armed"
  fi
  if [ -n "$t_announced" ]; then
    since="$(elapsed "$t_announced")"
    if [ "$part_state" = none ] && awk -v s="$since" -v a="$part_after" 'BEGIN { exit !(s >= a) }'; then
      say "PARTITION: $part_host cut off for $part_dur s at +$since s into trial $at_trial"
      cg_link "$part_host" down; t_down="$(now)"; part_state=done
      # Timed by sleep, not by this (slower) polling loop.
      ( sleep "$part_dur"; cg_link "$part_host" up
        say "PARTITION over: $part_host reconnected after $(elapsed "$t_down") s" ) &
    fi
    if [ "$kill_state" = none ]; then
      fire=0
      if is_seconds "$kill_when"; then
        if awk -v s="$since" -v a="$kill_when" 'BEGIN { exit !(s >= a) }'; then
          kill -KILL "${pid_of[$kill_host]}" 2>/dev/null; { now; executed_now; } >"$logs/kill.time"; fire=1
        fi
      elif [ -s "$logs/kill.time" ]; then fire=1; fi
      if [ $fire -eq 1 ]; then
        t_kill="$(sed -n 1p "$logs/kill.time")"; kill_state=killed
        verdicts_before="$(grep -cE "trial $at_trial: (ok|aborted)" "$logs/referee.log" 2>/dev/null)"
        wait "${pid_of[$kill_host]}" 2>/dev/null
        say "KILL: SIGKILL to $kill_host (pid ${pid_of[$kill_host]}) at +$(awk -v a="$t_announced" -v b="$t_kill" 'BEGIN { printf "%.2f", b - a }') s into trial $at_trial ($kill_when: \"$(kill_trigger_text)\" in $(basename "$(kill_trigger_file)"))"
        executed="$(sed -n 2p "$logs/kill.time")"
        say "at the kill, agents that had executed in trial $at_trial: ${executed:-none}"
        if [ -f "$logs/hold.on" ]; then cg_unhold "$hold_host"; rm -f "$logs/hold.on"; say "HOLD lifted"; fi
        if [ "$kill_host" = referee ]; then
          if [ $restart -eq 1 ]; then sleep 0.5; start_referee; kill_state=restarted; else kill_state=done; fi
        fi
      fi
    fi
    if [ "$kill_state" = killed ] && [ "$kill_host" != referee ] &&
       [ "$(grep -cE "trial $at_trial: (ok|aborted)" "$logs/referee.log")" -gt "$verdicts_before" ]; then
      say "VERDICT $(elapsed "$t_kill") s after the kill: $(verdict_line | sed 's/^cograsp-referee: //')"
      if [ $restart -eq 1 ]; then start_agent "$kill_host"; fi
      kill_state=done
    fi
    if [ "$kill_state" = restarted ] && [ -n "$(verdict_line)" ]; then
      say "VERDICT of the restarted referee, $(elapsed "$t_kill") s after the kill: $(verdict_line | sed 's/^cograsp-referee: //')"
      kill_state=done
    fi
  fi
  if awk -v s="$(elapsed "$t_run")" -v t="$timeout" 'BEGIN { exit !(s >= t) }'; then
    say "TIMEOUT: the run took more than $timeout s; stopping it"; code=124; break
  fi
  sleep 0.05
done
[ "$kill_state" = killed ] && say "no verdict for trial $at_trial after the kill"

say "run finished after $(elapsed "$t_run") s, referee exit code $code"
for h in "${hosts[@]}"; do
  if ip netns exec "$(cg_ns "$h")" nft list table inet cgfault >/dev/null 2>&1; then
    say "host $h: datagrams dropped out/in: $(cg_loss_counts "$h" | sed 's/ /\//')"
  fi
done
if [ -f "$out/results.jsonl" ]; then
  printf '%-20s %-8s %-10s %8s  %s\n' trial status choices seconds "observation latency / reason" >&2
  jq -r '[.trial, .status, ([.agents[].choice|tostring]|join(",")), (.seconds|tostring),
          (if .status == "ok" then ([.latencies // {} | to_entries[] | select(.value.observation_s != null) |
             "\(.key)=\(.value.observation_s*10000|round/10) ms"] | join(" ")) else .reason end)] | @tsv' \
     "$out/results.jsonl" 2>/dev/null |
    while IFS=$'\t' read -r t s c sec rest; do
      printf '%-20s %-8s %-10s %8.2f  %s\n' "$t" "$s" "$c" "$sec" "$rest" >&2
    done
fi
exit "${code:-1}"
