#!/usr/bin/env bash
# The main job: installs and builds (setup.sh), then runs the shipped default
# trial — two Barrett hands on the box, task T3, method DE — as three DDS
# processes (referee + two agents), and prints the result table and the path of
# the trial's replay page (OUT/<trial>/replay.html, docs/replay.md).
#   launch_scripts/demo.sh [TRIAL.yaml] [OUT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/launch_scripts/setup.sh"
trial="${1:-$root/config/trials/box-T3-DE.yaml}"
out="${2:-$root/results/demo}"
exec bash "$root/launch_scripts/run_trial.sh" "$trial" "$out"
