#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan + UBSan) and runs each
# for a bounded time, seeded from the shipped scenes and fuzz/corpus.
#
#   fuzz/run.sh [SECONDS_PER_FUZZER]     (default 20)
#
# Prints each fuzzer's executions; exits non-zero if any fuzzer found a crash, a leak,
# undefined behaviour or a timeout (the input is kept in build/fuzz/findings/).
# Corpora grow in build/fuzz/corpus-*, never in the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)" >/dev/null
out=build/fuzz
mkdir -p "$out/findings"

seed() {  # name, then seed files (a selector byte is prepended where the target needs one)
  local dir="$out/corpus-$1"; shift
  mkdir -p "$dir"
  cp -n "$@" "$dir"/ 2>/dev/null || true
}
seed scene scenes/*.yaml scenes/lectures/*.yaml fuzz/corpus/scene/*
seed gltf fuzz/corpus/gltf/*
seed mesh fuzz/corpus/mesh/*

# Findings already understood, kept as fuzz/regressions/<target>-<what>, are replayed
# first: each must now pass (its target, run once on the file).
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp
status=0
for input in fuzz/regressions/*-*; do
  target=fuzz_${input##*/}; target=${target%%-*}
  "$out/fuzz/$target" "$input" >"$out/regression.log" 2>&1 ||
    { echo "regression $input fails again:"; grep -m5 -E 'ERROR|SUMMARY' "$out/regression.log"; status=1; }
done
for name in scene gltf mesh; do
  log="$out/fuzz_$name.log"
  # -rss_limit_mb: a bounded loader must never need more; -timeout: nor hang.
  if "$out/fuzz/fuzz_$name" "$out/corpus-$name" -max_total_time="$seconds" -timeout=10 \
       -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$out/findings/$name-" \
       -print_final_stats=1 >"$log" 2>&1; then
    result=ok
  else
    result=FOUND
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  corpus=$(ls "$out/corpus-$name" | wc -l)
  echo "fuzz_$name: $result, $runs executions in ${seconds}s, corpus $corpus inputs"
  [ "$result" = ok ] || grep -m5 -E 'ERROR|SUMMARY|runtime error' "$log" || true
done
exit $status
