#!/usr/bin/env bash
# Creates the fault-harness network by hand (docs/faults.md): a bridge namespace
# PREFIX-br and one namespace PREFIX-HOST per host, 10.77.0.N/24 in host order.
#
#   launch_scripts/netns_up.sh PREFIX HOST [HOST ...]   e.g. netns_up.sh cg$$ referee a1 a2
#
# Run programs with `ip netns exec PREFIX-HOST ...`; remove everything with
# launch_scripts/netns_down.sh PREFIX. PREFIX is "cg<PID>" like the harness's
# runs: PID should be a process that lives while you use the network (your
# shell's $$), because fault_trial.sh and `netns_down.sh --stale` remove the
# namespaces of any cg<PID> whose process is gone.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/launch_scripts/lib/netns.sh"
[ $# -ge 2 ] || { sed -n "2,11p" "$0" >&2; exit 2; }
[[ "$1" =~ ^cg[0-9]+$ ]] || { echo "netns_up.sh: PREFIX: expected cg<digits>, got '$1'" >&2; exit 2; }
why="$(cg_available)" || { echo "netns_up.sh: $why" >&2; exit 77; }
CG_PREFIX="$1"; shift
if ip netns list | awk '{print $1}' | grep -q "^$CG_PREFIX-"; then
  echo "netns_up.sh: namespaces $CG_PREFIX-* exist already" >&2; exit 2
fi
cg_net_create "$@" || { cg_net_destroy; exit 1; }
