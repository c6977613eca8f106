#!/usr/bin/env bash
# tools/run-fuzz.sh [SECONDS] [HARNESS...]: runs each libFuzzer harness of build/fuzz (the
# `fuzz` preset) for SECONDS (default 60) on a copy of its seed corpus
# (tests/fuzz/corpus/<harness>/). Inputs that crash readers owned by another branch are kept
# in tests/fuzz/regressions/ (replay one: build/fuzz/tests/fuzz/<harness> FILE). Crashes, leaks, timeouts (> 10 s per input) and out-of-memory
# (> 2 GB) fail the run; the reproducer is left in build/fuzz/findings/<harness>/.
# HEW_FUZZ_JOBS (default 1) runs that many harnesses at once. HEW_FUZZ_SEED (default 0: a new
# random seed per run) fixes libFuzzer's seed: CI uses 1, so that a red run is replayed by the
# same command on the same corpus.
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
bin=build/fuzz/tests/fuzz
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for f in tests/fuzz/corpus/*/; do harnesses+=("$(basename "$f")"); done
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
work=build/fuzz/work
mkdir -p "$work" build/fuzz/findings
run_one() {
  local h=$1 corpus=$work/$1 out=build/fuzz/findings/$1
  [ -x "$bin/$h" ] || { echo "fuzz: $h: no $bin/$h (cmake --build --preset fuzz)"; return 1; }
  rm -rf "$corpus"
  mkdir -p "$corpus" "$out"
  cp tests/fuzz/corpus/"$h"/* "$corpus"/ 2>/dev/null
  local log=$work/$h.log
  TMPDIR=$work "$bin/$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -seed="${HEW_FUZZ_SEED:-0}" -artifact_prefix="$out/" -print_final_stats=1 "$corpus" > "$log" 2>&1
  local r=$?
  local execs
  execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
  if [ "$r" -eq 0 ]; then
    echo "fuzz: $h ok, ${execs:-?} executions in ${seconds} s"
  else
    echo "fuzz: $h FAILED (exit $r), reproducer in $out/; log tail:"
    tail -n 40 "$log"
  fi
  return "$r"
}
failed=0
jobs=${HEW_FUZZ_JOBS:-1}
pids=()
for h in "${harnesses[@]}"; do
  run_one "$h" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit "$failed"
