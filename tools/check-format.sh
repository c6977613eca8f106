#!/usr/bin/env bash
# Fails (exit 1) if any C++ source under core/ widgets/ app/ tests/ differs from what the
# repository's .clang-format makes of it; prints the first offending lines and the files to
# fix. Fix with: tools/format.sh (or tools/format.sh FILE...). Run by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(bash tools/clang-format-bin.sh)
echo "check-format: $("$cf" --version)"
mapfile -d '' files < <(bash tools/format-files.sh)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# One clang-format for all files; --dry-run -Werror reports 'FILE:LINE:COL: error: ...'.
if "$cf" --dry-run -Werror --style=file "${files[@]}" > "$log" 2>&1; then
  echo "check-format: all ${#files[@]} files formatted"
  exit 0
fi
head -n 60 "$log"
mapfile -t bad < <(grep -oE '^[^:[:space:]]+\.(h|cpp):[0-9]+:[0-9]+: error' "$log" | cut -d: -f1 | sort -u)
echo "check-format: ${#bad[@]} of ${#files[@]} files are not formatted; run tools/format.sh:"
printf '  %s\n' "${bad[@]}"
exit 1
