#!/usr/bin/env bash
# Whole-process time of the demo trial with and without DDS Security, in
# paired runs (plain then secure, N times); prints each pair and the medians.
#   tests/security/overhead.sh [N] [TRIAL.yaml]
# Environment: COGRASP_BUILD (default build/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
n="${1:-7}" trial="${2:-$root/config/trials/box-T3-DE.yaml}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
bash "$root/launch_scripts/make_keystore.sh" "$work/ks" referee a1 a2 2>/dev/null
run() {  # $1 = label, rest = extra options; prints seconds
  local t0 t1
  t0=$(date +%s.%N)
  bash "$root/launch_scripts/run_trial.sh" --out "$work/out-$1" "${@:2}" "$trial" >/dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}
plain=() secure=()
for i in $(seq "$n"); do
  p=$(run plain-$i) s=$(run secure-$i --security "$work/ks")
  plain+=("$p") secure+=("$s")
  echo "pair $i: plain $p s, secure $s s" >&2
done
median() { printf '%s\n' "$@" | sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
mp=$(median "${plain[@]}") ms=$(median "${secure[@]}")
echo "median plain $mp s, secure $ms s, ratio $(awk -v a="$ms" -v b="$mp" 'BEGIN { printf "%.2f", a / b }')"
