#!/usr/bin/env bash
# The cost of DDS Security on the demo trial: N pairs of whole-process runs of
# launch_scripts/run_trial.sh, plain and with --security, the order alternating
# from pair to pair (plain first in odd pairs). Per run: wall time, user and
# system CPU time of the whole process tree (/usr/bin/time; run_trial.sh waits
# for the referee and every agent), and the observation latency a2 measured for
# a1's observation (result.json, latencies.a2.observation_s). Prints each pair,
# then the medians and the load averages before and after.
#   tests/security/overhead.sh [N] [TRIAL.yaml]
# Environment: COGRASP_BUILD (default build/), COGRASP_DOMAIN (default 230, a
# domain no test uses).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
n="${1:-7}" trial="${2:-$root/config/trials/box-T3-DE.yaml}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
bash "$root/launch_scripts/make_keystore.sh" "$work/ks" referee a1 a2 >/dev/null 2>&1
id="$(awk '/^ *id:/ { print $2; exit }' "$trial")"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
run() {  # $1 = label, rest = extra options; appends "label wall user sys latency" to runs.txt
  local out="$work/out-$1"
  /usr/bin/time -f '%e %U %S' -o "$work/time-$1" \
    bash "$root/launch_scripts/run_trial.sh" --out "$out" --domain "${COGRASP_DOMAIN:-230}" "${@:2}" "$trial" >/dev/null 2>&1 ||
    { echo "overhead.sh: run $1 failed (see $out/logs)" >&2; trap - EXIT; exit 1; }
  python3 - "$1" "$(cat "$work/time-$1")" "$out/$id/result.json" >>"$work/runs.txt" <<'EOF'
import json, sys
label, times, path = sys.argv[1], sys.argv[2].split(), sys.argv[3]
r = json.load(open(path))
assert r["status"] == "ok", r.get("reason")
print(label, *times, r["latencies"]["a2"]["observation_s"])
EOF
}
for i in $(seq "$n"); do
  if [ $((i % 2)) -eq 1 ]; then run "plain-$i"; run "secure-$i" --security "$work/ks"
  else run "secure-$i" --security "$work/ks"; run "plain-$i"; fi
  grep -E -- "-$i " "$work/runs.txt" | sed "s/^/pair $i: /" >&2
done
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$work/runs.txt" "$load_before" "$load_after" <<'EOF'
import statistics, sys
runs = {"plain": [], "secure": []}
for line in open(sys.argv[1]):
    label, wall, user, system, latency = line.split()
    runs[label.split("-")[0]].append((float(wall), float(user) + float(system), float(latency)))
med = {k: [statistics.median(col) for col in zip(*v)] for k, v in runs.items()}
# Pairs ran back to back, so their differences cancel most of the load's drift.
diff = [statistics.median(sr[c] - pr[c] for pr, sr in zip(runs["plain"], runs["secure"]))
        for c in range(3)]
print(f"{len(runs['plain'])} pairs; median wall: plain {med['plain'][0]:.2f} s, secure "
      f"{med['secure'][0]:.2f} s (x{med['secure'][0] / med['plain'][0]:.2f}); median CPU (user+sys): "
      f"plain {med['plain'][1]:.2f} s, secure {med['secure'][1]:.2f} s "
      f"(x{med['secure'][1] / med['plain'][1]:.2f}); median observation latency: plain "
      f"{med['plain'][2] * 1e3:.2f} ms, secure {med['secure'][2] * 1e3:.2f} ms; "
      f"median paired difference secure - plain: wall {diff[0]:+.2f} s, CPU {diff[1]:+.2f} s, "
      f"latency {diff[2] * 1e3:+.2f} ms; "
      f"load average before {sys.argv[2]}, after {sys.argv[3]}")
EOF
