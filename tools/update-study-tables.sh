#!/usr/bin/env bash
# Regenerates the README's study tables from the binary: every block
#   <!-- generated: NAME (tools/update-study-tables.sh; do not edit) -->
#   ...
#   <!-- end generated: NAME -->
# is replaced by the markdown the binary writes for NAME (the commands below, the only place
# the studies' parameters are written down). With --check it changes nothing and fails, with
# a diff, when a committed block differs from what the binary gives now (the slow test
# app_StudyTablesTest runs it so).
#
#   tools/update-study-tables.sh [--check] [BINARY] [README]
#   (defaults: build/default/app/handeye-workbench, README.md; about 70 s on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
bin=${1:-$root/build/default/app/handeye-workbench}
readme=${2:-$root/README.md}
data=${HEW_DATASETS_DIR:-$root/../shared/datasets}
[ -x "$bin" ] || { echo "update-study-tables: no executable $bin: build first" >&2; exit 2; }
[ -f "$readme" ] || { echo "update-study-tables: no $readme" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# NAME COMMAND...: runs COMMAND quietly (its log kept for a failure).
study() {
  local name=$1
  shift
  if ! "$@" > "$tmp/$name.log" 2>&1; then
    echo "update-study-tables: '$*' failed:" >&2
    tail -n 20 "$tmp/$name.log" >&2
    exit 1
  fi
}
study handeye "$bin" study handeye --trials 1000 --seed 1995 --out "$tmp/handeye"
cp "$tmp/handeye/handeye-study.md" "$tmp/study-handeye.md"
study robot-world "$bin" study robot-world --trials 500 --seed 2010 --out "$tmp/robot-world"
cp "$tmp/robot-world/robot-world-study.md" "$tmp/study-robot-world.md"
study projection "$bin" study projection --trials 200 --seed 2022 --out "$tmp/projection"
cp "$tmp/projection/projection-study.md" "$tmp/study-projection.md"
study pose "$bin" study pose --out "$tmp/pose"
cp "$tmp/pose/pose_summary.md" "$tmp/study-pose.md"

# Tab. 2.1 and 2.4 for the ViSP Franka set: motions against the first sample, as the thesis.
v=$tmp/visp
mkdir -p "$v"
study visp-import "$bin" import visp "$data/visp-franka-eye-in-hand" --setup eye-in-hand \
  --target chessboard --cols 9 --rows 6 --square 0.0236 -o "$v/visp.json"
study visp-calibrate "$bin" calibrate "$v/visp.json"
study visp-export "$bin" export "$v/visp.json" --format pose-csv -o "$v/camera.csv"
study visp-axxb "$bin" solve --robot-poses "$v/camera_robot.csv" --camera-poses "$v/camera.csv" \
  --motions first --method tsai-lenz,quaternion,nonlinear,tsai-lenz-weighted,quaternion-weighted,maximum-likelihood \
  --thesis-table "$v/axxb.md"
study visp-axzb "$bin" solve --robot-poses "$v/camera_robot.csv" --camera-poses "$v/camera.csv" \
  --problem robot-world --thesis-table "$v/axzb.md"
{ cat "$v/axxb.md"; echo; cat "$v/axzb.md"; } > "$tmp/visp-residuals.md"

# Replace each block's body by $tmp/NAME.md; a block whose NAME has no file is an error.
awk -v dir="$tmp" '
  /^<!-- generated: [a-z0-9-]+ / {
    print
    name = $3
    file = dir "/" name ".md"
    if ((getline line < file) <= 0) { print "no generator for block " name > "/dev/stderr"; exit 3 }
    print line
    while ((getline line < file) > 0) print line
    close(file)
    skipping = 1
    next
  }
  /^<!-- end generated: / { skipping = 0 }
  !skipping { print }
' "$readme" > "$tmp/README.new"
if [ "$check" -eq 1 ]; then
  if ! diff -u "$readme" "$tmp/README.new"; then
    echo "update-study-tables: the README's generated tables differ from the binary's output:" \
      "run tools/update-study-tables.sh and commit README.md" >&2
    exit 1
  fi
  echo "update-study-tables: the README's generated tables match the binary"
else
  cp "$tmp/README.new" "$readme"
  echo "update-study-tables: $(grep -c '^<!-- generated: ' "$readme") blocks written into $readme"
fi
