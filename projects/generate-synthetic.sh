#!/bin/sh
# Regenerates the synthetic sample sessions (images, session.json, ground_truth.json).
# Usage: projects/generate-synthetic.sh [path/to/handeye-workbench]
set -e
exe=${1:-build/app/handeye-workbench}
here=$(dirname "$0")
for setup in eye-in-hand eye-to-hand; do
  rm -rf "$here/synthetic-$setup"
  "$exe" simulate -o "$here/synthetic-$setup" --setup $setup --samples 10 --width 480 --height 360 \
    --noise 1.0 --blur 0.8 --robot-noise-mm 0.1 --robot-noise-deg 0.01 --seed 7
done
