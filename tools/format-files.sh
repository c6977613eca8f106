#!/usr/bin/env bash
# Lists the C++ sources that clang-format owns (NUL-separated, relative to the repo root):
# every *.h and *.cpp tracked by git under core/ widgets/ app/ tests/. Used by format.sh and
# check-format.sh so that both see the same files.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z -- 'core/*.h' 'core/*.cpp' 'widgets/*.h' 'widgets/*.cpp' \
  'app/*.h' 'app/*.cpp' 'tests/*.h' 'tests/*.cpp'
