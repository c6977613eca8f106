#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds the workbench and solves the sample eye-in-hand
# session of projects/ headless, printing every solver's result.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/bootstrap-debian.sh
cmake --preset default > /dev/null
cmake --build --preset default --target handeye-workbench -- -j"$(nproc)"
./build/default/app/handeye-workbench solve \
  --robot-poses projects/sample-eye-in-hand/robot_poses.csv \
  --camera-poses projects/sample-eye-in-hand/camera_poses.csv \
  --json build/default/sample-result.json
# Then the workbench itself on the sample session: the GUI when a display is present, the
# headless report (3D scene, residual plots, result.json, report.html) otherwise.
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  cmake --build --preset default --target handeye-workbench -- -j"$(nproc)" > /dev/null
  exec ./build/default/app/handeye-workbench --gui projects/sample-eye-in-hand
else
  ./build/default/app/handeye-workbench --headless projects/sample-eye-in-hand --report build/default/sample-report
  echo "no display: the report is build/default/sample-report/report.html"
fi
