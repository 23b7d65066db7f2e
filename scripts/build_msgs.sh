#!/usr/bin/env bash
# Build and install the interface packages of msgs/ into the virtual environment.
# The venv is the install space: libraries land in .venv/lib, the ament index in .venv/share.
set -euo pipefail
VENV="${1:-.venv}"
VENV="$(cd "$VENV" && pwd)"
export VIRTUAL_ENV="$VENV"
export AMENT_PREFIX_PATH="$VENV"
export PATH="$VENV/bin:$PATH"
mkdir -p build
# the vendored standard packages first (nothing of ours depends on them), in a fixed order.
for pkg in tf2_msgs nav2_msgs hybridnav_msgs; do
  log="build/$pkg.log"
  echo "building msgs/$pkg (log: $log)"
  if ! { cmake -S "msgs/$pkg" -B "build/$pkg" \
          -DCMAKE_PREFIX_PATH="$VENV" -DCMAKE_INSTALL_PREFIX="$VENV" \
          -DPython3_EXECUTABLE="$VENV/bin/python" -DBUILD_TESTING=OFF \
        && cmake --build "build/$pkg" -j "$(nproc)" \
        && cmake --install "build/$pkg"; } >"$log" 2>&1; then
    echo "error: building msgs/$pkg failed; last lines of $log:" >&2
    tail -n 30 "$log" >&2
    exit 1
  fi
done
"$VENV/bin/python" -c "import hybridnav_msgs.msg, hybridnav_msgs.srv, tf2_msgs.msg, nav2_msgs.action" \
  || { echo "error: msgs built but hybridnav_msgs/tf2_msgs/nav2_msgs do not import from $VENV" >&2; exit 1; }
echo "msgs installed into $VENV"
