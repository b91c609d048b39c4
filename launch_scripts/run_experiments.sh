#!/usr/bin/env bash
# Runs an experiment (config/experiments/*.yaml): expands it into trial files,
# runs every trial not yet in OUT/results.jsonl (resumable), writes OUT/report.md
# with its figures and OUT/index.html linking them and each trial's replay page.
# See docs/experiments.md.
#
#   launch_scripts/run_experiments.sh CONFIG.yaml OUT [--in-process] [--jobs N] [--no-heatmaps]
#                                     [--security KEYSTORE] [--shard K/N | --report-only]
#
# --shard K/N (1-based, e.g. a Slurm array job's $SLURM_ARRAY_TASK_ID/N): runs only
# shard K's trials, in OUT/shards/K-of-N/ (its own results.jsonl, trial files and
# cache), and writes no report. Afterwards one call without --shard (or with
# --report-only, which runs nothing) merges every shard into OUT/ and reports.
#
# Default: every trial over DDS processes (launch_scripts/run_trial.sh, batches of
# COGRASP_DDS_BATCH=10 trials per call, --jobs N batches at a time, each on the
# domain of its --jobs slot (below; two batches at a time never share one); agents keep their closed grasps in OUT/cache/ (one entry per object, hand, pre-planner and seed),
# so every batch after the first pre-plans nothing it has closed before). --in-process: one process, shared
# pre-planning, --jobs N worker threads. Environment: COGRASP_BUILD (build tree,
# default build/; built with setup.sh when the tools are missing),
# COGRASP_SECURITY_KEYSTORE (= --security: DDS Security for the DDS runs, docs/security.md).
# Exit codes: 0 ok, 1 some trials failed, 2 bad input, 3 DDS launcher missing.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${COGRASP_BUILD:-$root/build}"
config="" out="" in_process=0 jobs=0 report_flags=() shard="" report_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --in-process) in_process=1; shift ;;
    --jobs) jobs="${2:-}"; shift 2 ;;
    --no-heatmaps) report_flags+=(--no-heatmaps); shift ;;
    --security) export COGRASP_SECURITY_KEYSTORE="${2:-}"; shift 2 ;;  # read by run_trial.sh
    --shard) shard="${2:-}"; shift 2 ;;
    --report-only) report_only=1; shift ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    -*) echo "run_experiments.sh: unknown option $1" >&2; exit 2 ;;
    *) if [ -z "$config" ]; then config="$1"; elif [ -z "$out" ]; then out="$1";
       else echo "run_experiments.sh: unexpected argument $1" >&2; exit 2; fi; shift ;;
  esac
done
if [ -z "$config" ] || [ -z "$out" ]; then
  echo "usage: run_experiments.sh CONFIG.yaml OUT [--in-process] [--jobs N] [--shard K/N | --report-only]" >&2; exit 2
fi
if ! [[ "$jobs" =~ ^[0-9]+$ ]]; then echo "run_experiments.sh: --jobs: not a number: $jobs" >&2; exit 2; fi
if [ ! -f "$config" ]; then echo "run_experiments.sh: $config: no such file" >&2; exit 2; fi
work="$out" shard_args=()
if [ -n "$shard" ]; then
  if [ "$report_only" = 1 ]; then echo "run_experiments.sh: --shard and --report-only exclude each other" >&2; exit 2; fi
  if ! [[ "$shard" =~ ^([0-9]{1,6})/([0-9]{1,6})$ ]] || [ $((10#${BASH_REMATCH[1]})) -lt 1 ] ||
     [ $((10#${BASH_REMATCH[1]})) -gt $((10#${BASH_REMATCH[2]})) ]; then
    echo "run_experiments.sh: --shard: '$shard' is not K/N with 1 <= K <= N" >&2; exit 2
  fi
  work="$out/shards/$((10#${BASH_REMATCH[1]}))-of-$((10#${BASH_REMATCH[2]}))"  # = cograsp-experiment's
  shard_args=(--shard "$shard")
fi

tool="$build/common/experiment/cograsp-experiment"
if [ ! -x "$tool" ]; then
  echo "run_experiments.sh: $tool missing: building with launch_scripts/setup.sh" >&2
  bash "$root/launch_scripts/setup.sh" || exit 1
  build="$root/build"; tool="$build/common/experiment/cograsp-experiment"
fi
mkdir -p "$work"
"$tool" expand "$config" "$out" "${shard_args[@]}" || exit $?
# Without --shard: the shards' records and trial folders first join OUT's.
if [ -z "$shard" ]; then "$tool" merge "$config" "$out" || exit $?; fi

status=0
if [ "$report_only" = 1 ]; then
  :
elif [ "$in_process" = 1 ]; then
  "$tool" run "$config" "$out" --jobs "$jobs" "${shard_args[@]}" >/dev/null
  status=$?
else
  launcher="$root/launch_scripts/run_trial.sh"
  if [ ! -f "$launcher" ]; then
    echo "run_experiments.sh: $launcher is missing: the DDS runs are skipped (use --in-process)" >&2
    exit 3
  fi
  mapfile -t pending < <("$tool" pending "$config" "$out" "${shard_args[@]}")
  total=$(wc -l < "$work/trials/index.jsonl")
  done_before=$((total - ${#pending[@]}))
  echo "run_experiments.sh: $total trials, $done_before already done, ${#pending[@]} to run over DDS" >&2
  [ "$jobs" -ge 1 ] || jobs=1
  batch="${COGRASP_DDS_BATCH:-10}"   # trials per run_trial.sh call (one set of agent processes)
  start=$(date +%s) finished=0
  progress() {
    local now elapsed left
    now=$(date +%s); elapsed=$((now - start))
    left=$(( finished > 0 ? elapsed * (${#pending[@]} - finished) / finished : 0 ))
    printf 'run_experiments.sh: [%d/%d] elapsed %ds, left ~%ds\n' \
      $((done_before + finished)) "$total" "$elapsed" "$left" >&2
  }
  # One batch; if run_trial.sh refuses it as a whole (exit 2: e.g. an agent id with
  # different hands in a heterogeneous sweep), its trials run one by one.
  run_batch() {
    local log="$work/trials/dds-$1.log" domain="$2"; shift 2
    COGRASP_BUILD="$build" bash "$launcher" --out "$work" --cache "$work/cache" --domain "$domain" \
      "$@" >"$log" 2>&1
    local code=$?
    if [ $code -eq 2 ] && [ $# -gt 1 ]; then
      code=0
      for t in "$@"; do
        COGRASP_BUILD="$build" bash "$launcher" --out "$work" --cache "$work/cache" --domain "$domain" \
          "$t" >>"$log" 2>&1 || code=1
      done
    fi
    return $code
  }
  # Each batch running at the same time has a domain of its own: slot s of the
  # --jobs slots uses (D + 37 s) mod 233 (233 is prime, so --jobs up to 233 never
  # share one), D = COGRASP_DOMAIN or 20 + this script's pid % 100.
  first_domain="${COGRASP_DOMAIN:-$((20 + $$ % 100))}"
  declare -A slot_of=()
  free_slots=()
  for ((s = 0; s < jobs; s++)); do free_slots+=("$s"); done
  running=0 index=0 ended=""
  for ((first = 0; first < ${#pending[@]}; first += batch)); do
    chunk=("${pending[@]:first:batch}")
    if [ "$running" -ge "$jobs" ]; then
      wait -n -p ended || status=1
      free_slots+=("${slot_of[$ended]}"); unset "slot_of[$ended]"
      running=$((running - 1)); finished=$((finished + batch)); progress
    fi
    slot="${free_slots[0]}"; free_slots=("${free_slots[@]:1}")
    run_batch "$index" "$(( (first_domain + 37 * slot) % 233 ))" "${chunk[@]}" &
    slot_of[$!]="$slot"
    running=$((running + 1)); index=$((index + 1))
  done
  while [ "$running" -gt 0 ]; do
    wait -n || status=1
    running=$((running - 1)); finished=$((finished + batch))
    [ "$finished" -le "${#pending[@]}" ] || finished=${#pending[@]}
    progress
  done
fi
if [ -n "$shard" ]; then
  echo "run_experiments.sh: shard $shard: results in $work/results.jsonl; when every shard is done:" \
    "run_experiments.sh $config $out --report-only" >&2
  exit "$status"
fi
"$tool" report "$config" "$out" "${report_flags[@]}" || status=1
echo "run_experiments.sh: report: $out/report.md" >&2
# OUT/index.html: the report, its figures and every trial's replay page.
if [ -x "$build/common/replay/cograsp-index" ]; then
  "$build/common/replay/cograsp-index" "$out" || status=1
fi
exit "$status"
