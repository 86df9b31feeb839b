#!/usr/bin/env bash
# Builds msg_defs/ratatouille_msgs (rosidl, from the PyPI ROS packages) and installs it into
# the given venv. Skips the build when the .msg files and CMakeLists are unchanged.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${1:-$root/.venv}"
src="$root/msg_defs/ratatouille_msgs"
stamp="$venv/.ratatouille-msgs-built"
want="$(cat "$src"/CMakeLists.txt "$src"/package.xml "$src"/msg/*.msg | sha256sum | cut -d' ' -f1)"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] \
   && "$venv/bin/python" -c "import ratatouille_msgs.msg" 2>/dev/null; then
    exit 0
fi
echo "[setup] building the ratatouille_msgs interfaces"
build="$venv/build/ratatouille_msgs"
rm -rf "$build"
mkdir -p "$build"
export PATH="$venv/bin:$PATH"
# Loopback only, even for the generators' imports of rclpy-adjacent modules.
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export AMENT_PREFIX_PATH="$venv"
export CMAKE_PREFIX_PATH="$venv"
cmake -S "$src" -B "$build" -DCMAKE_PREFIX_PATH="$venv" -DCMAKE_INSTALL_PREFIX="$venv" \
      -DPython3_EXECUTABLE="$venv/bin/python3" -DBUILD_TESTING=OFF -DCMAKE_BUILD_TYPE=Release \
      > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j 2 > "$build/build.log" 2>&1 || { tail -60 "$build/build.log"; exit 1; }
cmake --install "$build" > "$build/install.log" 2>&1 || { tail -30 "$build/install.log"; exit 1; }
"$venv/bin/python" -c "import ratatouille_msgs.msg"
echo "$want" > "$stamp"
