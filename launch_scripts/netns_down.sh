#!/usr/bin/env bash
# Removes a fault-harness network: kills every process in its namespaces, then
# deletes them (links, nft tables and qdiscs go with them).
#
#   launch_scripts/netns_down.sh PREFIX     the namespaces PREFIX-* (netns_up.sh)
#   launch_scripts/netns_down.sh --stale    leftovers of killed fault_trial.sh runs
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/launch_scripts/lib/netns.sh"
[ $# -eq 1 ] || { sed -n '2,6p' "$0" >&2; exit 2; }
if [ "$1" = --stale ]; then cg_cleanup_stale; exit 0; fi
[[ "$1" =~ ^cg[0-9]+$ ]] || { echo "netns_down.sh: PREFIX: expected cg<digits>, got '$1'" >&2; exit 2; }
CG_PREFIX="$1"
cg_net_destroy
