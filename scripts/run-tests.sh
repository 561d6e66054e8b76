#!/usr/bin/env bash
# The whole test suite, as CI runs it (the README's second command):
#   1. the release build and every CTest test (unit, golden, other Embree ISAs, and
#      the render farm on a single-node Slurm cluster: label slurm, needs root);
#   2. the same tests built with AddressSanitizer + UndefinedBehaviorSanitizer (the
#      `debug` preset): any report fails its test, so fails this script. All but the
#      reruns through Embree's other code paths (label isa: Debian's Embree is not
#      instrumented, so under the sanitizers they run our same instrumented code a
#      second and third time: 7 of the stage's 20 minutes of test time), the
#      Slurm test, which would take 3.4 minutes more under the sanitizers: the quatray
#      commands it runs (animate shards, assemble) are unit-tested here already; and the
#      install tests (label install: a sanitizer build links OpenImageIO in, so it has no
#      module to install; what they check does not depend on the build flags);
#   3. a short bounded fuzz run of every fuzzer (fuzz/run.sh, QUATRAY_FUZZ_SECONDS
#      each, default 20), replaying the kept findings first.
# Stops at the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
step() { printf '\n=== %s\n' "$*"; }
step "release build and tests"
cmake --preset release && cmake --build --preset release -j"$jobs" && ctest --preset release -j"$jobs"
step "the same tests under AddressSanitizer + UndefinedBehaviorSanitizer"
cmake --preset debug && cmake --build --preset debug -j"$jobs" && ctest --preset debug -j"$jobs" -LE 'slurm|install|isa'
step "fuzzing, ${QUATRAY_FUZZ_SECONDS:-20} s a fuzzer"
fuzz/run.sh "${QUATRAY_FUZZ_SECONDS:-20}"
