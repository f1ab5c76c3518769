#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer:
# configures build-asan/ with -DSAFETRACK_SANITIZE=ON, builds everything the
# tests need and runs ctest there. Any sanitizer report (memory error, leak,
# undefined behaviour) ends the process that made it with a non-zero status,
# so it fails its test.
#   tests/sanitize.sh [CTEST_ARGS...]   e.g. tests/sanitize.sh -R scenario
# JOBS (default 2) sets the build and ctest parallelism.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
jobs=${JOBS:-2}

start=$SECONDS
# RelWithDebInfo: optimized as the suite's timings expect, with line numbers
# in reports. The benchmarks are not tests, so they are not built.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSAFETRACK_SANITIZE=ON -DSAFETRACK_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$jobs" -- --no-print-directory -s
echo "sanitize.sh: build took $((SECONDS - start)) s"

# halt_on_error and -fno-sanitize-recover make every report fatal; UBSan's
# exit code must be set as ASan's is, or a report would exit with 0.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:print_stacktrace=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=86
export LSAN_OPTIONS=exitcode=87

# Tests that cannot run under the sanitizers, by ctest name (a regex).
excluded=()

start=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure -j "$jobs" \
  ${excluded[@]:+-E "$(IFS='|'; echo "${excluded[*]}")"} "$@" || status=$?
echo "sanitize.sh: ctest took $((SECONDS - start)) s"
exit "$status"
