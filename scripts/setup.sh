#!/usr/bin/env bash
# Creates .venv (when missing) and installs the project into it; does nothing when
# pyproject.toml has not changed since the last successful install (idempotent).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
py="${PYTHON:-python3}"
if [ ! -x "$venv/bin/python" ]; then
    echo "[setup] creating $venv"
    "$py" -m venv "$venv"
fi
stamp="$venv/.ratatouille-installed"
want="$(sha256sum "$root/pyproject.toml" | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "[setup] installing ratatouille and its pinned dependencies"
    # torch==2.13.0 is pinned first so pip takes the CPU build on disk, never a CUDA download.
    "$venv/bin/pip" install -q --disable-pip-version-check torch==2.13.0
    "$venv/bin/pip" install -q --disable-pip-version-check -e "$root[dev,ros]"
    echo "$want" > "$stamp"
fi
# The custom ROS interfaces (msg_defs/), built with rosidl into the venv (skipped when unchanged).
bash "$root/scripts/build_msgs.sh" "$venv"
