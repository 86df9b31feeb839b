#!/usr/bin/env bash
# Mutation testing (mutmut) of the modules that move the robot or poison data: slow, not in CI's
# default run. Report: runs/mutation/report.md. See scripts/mutation.py and docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
export OMP_NUM_THREADS=1 ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
exec .venv/bin/python scripts/mutation.py "$@"
