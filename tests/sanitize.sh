#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer:
# configures build-asan/ with -DSAFETRACK_SANITIZE=ON, builds everything the
# tests need and runs ctest there. Any sanitizer report (memory error, leak,
# undefined behaviour) ends the process that made it with its own exit
# status (85 ASan, 86 UBSan, 87 LeakSanitizer, never the CLI's 1 or 2), so
# it fails its test.
#   tests/sanitize.sh [CTEST_ARGS...]   e.g. tests/sanitize.sh -R Scenario
# (with CTEST_ARGS only the first pass below runs, with them).
# JOBS (default 2) sets the build and ctest parallelism.
set -euo pipefail
cd "$(dirname "$0")/.."
build="build-asan"
jobs=${JOBS:-2}

start=$SECONDS
# RelWithDebInfo: optimized as the suite's timings expect, with line numbers
# in reports. The benchmarks are not tests, so they are not built.
# File by file (not the default unity build), so that CI builds that way
# too: a file that compiles only with its batch neighbours fails here.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSAFETRACK_UNITY_BUILD=OFF -DSAFETRACK_SANITIZE=ON \
  -DSAFETRACK_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$jobs" -- --no-print-directory -s
echo "sanitize.sh: build took $((SECONDS - start)) s"

# Mesa's OSMesa (the software GL of the 3D views and report stills) leaks a
# few hundred bytes per context inside itself although the context is
# destroyed; leaks allocated by it are not ours.
suppressions=$PWD/$build/lsan.supp
echo "leak:libOSMesa.so" >"$suppressions"
# halt_on_error and -fno-sanitize-recover make every report fatal.
asan=halt_on_error=1:exitcode=85:detect_leaks=1:print_stacktrace=1
asan+=:check_initialization_order=1:detect_stack_use_after_return=1
export ASAN_OPTIONS=$asan
export UBSAN_OPTIONS=halt_on_error=1:exitcode=86:print_stacktrace=1
export LSAN_OPTIONS=exitcode=87:suppressions=$suppressions:print_suppressions=0
# Tests that bound a process's memory do it by RSS under the sanitizers
# (see tests/cli/limits_cli_test.sh).
export SAFETRACK_SANITIZER=1

# Two kinds of test run without the leak check, with every other check:
# - the OpenGL tests through EGL load Mesa's driver with dlopen and unload
#   it at eglTerminate, before the leak check at exit, so its leaks then
#   have no module to be suppressed by;
# - the end-to-end shell tests, whose safetrack processes draw the report's
#   3D still with Mesa's llvmpipe: at their exit LeakSanitizer's
#   stop-the-world tracer crashes here ("Tracer caught signal 11 ...
#   LeakSanitizer has encountered a fatal error", exit 87) before it can
#   check anything. The unit tests run the same parsers, figures and
#   renderers with the leak check on.
no_leak_check='^Backends/GlTest\..*/EGL|^[a-z0-9_]+_test$'

start=$SECONDS
status=0
log=$build/ctest.log
ctest --test-dir "$build" --output-on-failure -j "$jobs" -E "$no_leak_check" \
  "$@" | tee "$log" || status=$?
if [ $# -eq 0 ]; then
  ASAN_OPTIONS=$asan:detect_leaks=0 ctest --test-dir "$build" \
    --output-on-failure -j "$jobs" -R "$no_leak_check" | tee -a "$log" ||
    status=$?
fi
# Under SAFETRACK_REQUIRE_ALL (CI) a test that did not run fails too.
if [ -n "${SAFETRACK_REQUIRE_ALL:-}" ] && [ "$SAFETRACK_REQUIRE_ALL" != 0 ] &&
  grep -q "tests did not run" "$log"; then
  echo "sanitize.sh: tests did not run, and SAFETRACK_REQUIRE_ALL is set" >&2
  status=1
fi
echo "sanitize.sh: ctest took $((SECONDS - start)) s"
exit "$status"
