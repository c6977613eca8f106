#!/usr/bin/env bash
# Formats every C++ source under core/ widgets/ app/ tests/ in place with the repository's
# .clang-format. Usage: tools/format.sh [FILE...]  (no argument: the whole tree).
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(bash tools/clang-format-bin.sh)
if [ $# -gt 0 ]; then
  "$cf" -i --style=file "$@"
else
  bash tools/format-files.sh | xargs -0 -r "$cf" -i --style=file
fi
