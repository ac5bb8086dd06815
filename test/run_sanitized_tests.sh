#!/usr/bin/env bash
# Builds the test suite and the fuzz replay with AddressSanitizer and
# UndefinedBehaviorSanitizer in a build folder of its own, and runs them: the whole
# GoogleTest suite (the command-line tests run the sanitized tool too), then the seed
# corpus and the fuzz regressions. Any sanitizer report fails the run.
#   test/run_sanitized_tests.sh [BUILD_DIR]      (default: build-sanitize)
# Environment: JOBS (default 2), FUZZ_SECONDS (mutations after the replay, default 60),
# CXX (default g++; clang++ works too).
# About 15 minutes on 2 cores (the sanitized build dominates; the suite runs ~3x slower).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-sanitize}
jobs=${JOBS:-2}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DCYLINDRICAL_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j"$jobs" --target cylindrical_tests fuzz_tube_file_replay
root=$(pwd)
logs="$root/$build/sanitizer-logs"
rm -rf "$logs" && mkdir -p "$logs"
# Reports of every process (the tests run the tool as a child) go to $logs as well.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$logs/asan
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan
status=0
(cd "$build/test/Cylindrical_parameterization" && ../../bin/cylindrical_tests) || status=1
(cd "$build/test/fuzz" && ../../bin/fuzz_tube_file_replay --seed 1 --mutations 100000000 \
   --max-seconds "${FUZZ_SECONDS:-60}" "$root/test/fuzz/corpus" "$root/test/fuzz/regressions") || status=1
if [ -n "$(ls -A "$logs")" ]; then
  cat "$logs"/*
  status=1
fi
if [ $status -ne 0 ]; then
  echo "sanitized tests: FAILED (reports, if any, above and in $logs)"
  exit 1
fi
echo "sanitized tests: no findings"
