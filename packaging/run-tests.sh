#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages), builds everything and runs the whole test
# suite. GUI tests start their own X server (xvfb-run); nothing else is needed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/bootstrap-debian.sh
cmake --preset default > /dev/null
cmake --build --preset default -- -j"$(nproc)"
ctest --preset default -j"$(nproc)"
