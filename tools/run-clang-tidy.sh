#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy: bugprone-*, concurrency-*, warnings as errors) on the .cpp
# files of core/ and widgets/, using the compilation database of a configured build.
# Usage: tools/run-clang-tidy.sh [BUILD_DIR [FILE_REGEX]]
#   BUILD_DIR   a build with compile_commands.json (default build/default, configured with
#               the default preset; CMAKE_EXPORT_COMPILE_COMMANDS is on). Only configured:
#               nothing has to be compiled first.
#   FILE_REGEX  restricts the files (a regex on the absolute path), e.g. 'core/pose/'.
# HEW_TIDY_JOBS sets the parallel jobs (default 2). Exit status: non-zero on any error.
# HEW_TIDY_CLAIM_DIR=DIR shares the files between several runs started at once (as .ci/run
# does, one per lane): a run checks a file only if it is the first to create its mark in DIR.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build/default}" && pwd)
filter=${2:-}
if [ ! -f "$build/compile_commands.json" ]; then
  echo "run-clang-tidy: $build/compile_commands.json not found (cmake --preset default)" >&2
  exit 2
fi
tidy=""
for c in "${CLANG_TIDY:-}" clang-tidy-14 clang-tidy; do
  if [ -n "$c" ] && command -v "$c" > /dev/null; then tidy=$(command -v "$c"); break; fi
done
if [ -z "$tidy" ]; then
  echo "run-clang-tidy: clang-tidy not found (bash packaging/bootstrap-debian.sh installs it)" >&2
  exit 2
fi
jobs=${HEW_TIDY_JOBS:-2}
# The sources of core/ and widgets/ in the database (not tests/core, not build/ mocs).
mapfile -t files < <(python3 - "$build/compile_commands.json" "$root" "$filter" <<'PY'
import json, re, sys
db, root, filt = sys.argv[1], sys.argv[2], sys.argv[3]
pat = re.compile("^" + re.escape(root) + r"/(core|widgets)/.*\.cpp$")
seen = set()
for e in json.load(open(db)):
    f = e["file"]
    if pat.match(f) and (not filt or re.search(filt, f)) and f not in seen:
        seen.add(f)
        print(f)
PY
)
if [ ${#files[@]} -eq 0 ]; then
  echo "run-clang-tidy: no file of core/ or widgets/ in $build/compile_commands.json" >&2
  exit 2
fi
echo "run-clang-tidy: $("$tidy" --version | grep -i version | head -n1 | sed 's/^ *//'), ${#files[@]} files, -j$jobs"
# GCC's flags in the database that clang does not know are not errors.
extra=(-extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-ignored-optimization-argument)
runner=""
for c in run-clang-tidy-14 run-clang-tidy; do
  if command -v "$c" > /dev/null; then runner=$c; break; fi
done
log=$(mktemp)
trap 'rm -f "$log"' EXIT
set +e
if [ -n "${HEW_TIDY_CLAIM_DIR:-}" ]; then
  mkdir -p "$HEW_TIDY_CLAIM_DIR"
  # shellcheck disable=SC2016
  printf '%s\0' "${files[@]}" | xargs -0 -n 1 -P "$jobs" bash -c '
    mark=$0/$(printf %s "$3" | md5sum | cut -c1-32)
    mkdir "$mark" 2> /dev/null || exit 0
    echo "run-clang-tidy: checking $3"
    exec "$1" --quiet -p "$2" --extra-arg=-Wno-unknown-warning-option \
      --extra-arg=-Wno-ignored-optimization-argument "$3"' "$HEW_TIDY_CLAIM_DIR" "$tidy" "$build" > "$log" 2>&1
elif [ -n "$runner" ]; then
  # Each file's name as an anchored regex (run-clang-tidy matches its arguments as regexes).
  mapfile -t regexes < <(printf '%s\n' "${files[@]}" | sed -e 's/[][\.*^$+?(){}|]/\\&/g' -e 's/^/^/' -e 's/$/$/')
  "$runner" -quiet -j "$jobs" -p "$build" -clang-tidy-binary "$tidy" "${extra[@]}" "${regexes[@]}" > "$log" 2>&1
else
  printf '%s\0' "${files[@]}" | xargs -0 -n 1 -P "$jobs" "$tidy" --quiet -p "$build" "${extra[@]/-extra-arg/--extra-arg}" > "$log" 2>&1
fi
rc=$?
set -e
# run-clang-tidy colours its output and echoes each command: keep only the diagnostics.
sed -e 's/\x1b\[[0-9;]*m//g' "$log" | grep -vE "^$tidy |^run-clang-tidy: checking |^[0-9]+ warnings? generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter=|^[0-9]+ warnings? treated as errors?$|^Error while processing " || true
errors=$(sed -e 's/\x1b\[[0-9;]*m//g' "$log" | grep -cE ': error: .*\[[a-z-]+(,-warnings-as-errors)?\]$' || true)
warnings=$(sed -e 's/\x1b\[[0-9;]*m//g' "$log" | grep -cE ': warning: .*\[[a-z-]+.*\]$' || true)
checked=${#files[@]}
if [ -n "${HEW_TIDY_CLAIM_DIR:-}" ]; then checked=$(grep -c '^run-clang-tidy: checking ' "$log" || true); fi
echo "run-clang-tidy: $checked of ${#files[@]} files checked here, $errors errors, $warnings warnings (duplicates from shared headers included), exit $rc"
exit "$rc"
