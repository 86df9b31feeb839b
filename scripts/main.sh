#!/usr/bin/env bash
# The main job: sets up .venv (and the custom messages) if needed, then runs the whole ROS 2
# stack closed loop on the built-in simulator with the shipped model, and prints SR, CPM, NT
# and normalised reward beside `ratatouille eval` of the same policy (see README).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
cd "$root"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( (RANDOM % 100) + 1 ))}"
exec "$root/.venv/bin/ratatouille" stack-eval --compare --quiet "$@"
