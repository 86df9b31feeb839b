#!/usr/bin/env bash
# The test command: sets up .venv if needed, then runs the default (fast) test suite.
#   scripts/test.sh           default suite (slow tests excluded)
#   scripts/test.sh --slow    only the tests marked slow
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
cd "$root"
# Every process stays on loopback with its own domain (tests that start ROS set their own ids too).
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( (RANDOM % 100) + 1 ))}"
# One torch thread: the DDS tests run node processes beside the test process, and two OpenMP
# threads on a busy 2-core machine wait for each other (a training step measured 20x slower).
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
if [ "${1:-}" = "--slow" ]; then
    shift
    exec "$root/.venv/bin/python" -m pytest -m slow "$@"
fi
exec "$root/.venv/bin/python" -m pytest "$@"
