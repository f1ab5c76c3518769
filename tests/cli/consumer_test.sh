#!/usr/bin/env bash
# safetrack as a library: installs the build into a temporary prefix,
# configures and builds tests/consumer against it with find_package, runs it
# (40 steps of the default scenario and a PNG frame from above and in 3D) and checks that its
# trajectory is byte for byte the one `safetrack run` writes; with PYTHON
# set (a build with the module), the installed Python package too. Needs
# SAFETRACK, SOURCE_DIR and BUILD_DIR in the environment; CONSUMER_FLAGS
# (compiler flags, the sanitizers' in the sanitized build) is optional.
set -uo pipefail
source "$(dirname "$0")/cli_lib.sh"
stop() {
  fail "$1"
  finish consumer_test
}

cmake --install "$BUILD_DIR" --prefix "$work/prefix" >/dev/null ||
  stop "cmake --install failed"
[ -f "$work/prefix/lib/cmake/safetrack/safetrackConfig.cmake" ] ||
  fail "no package config installed"
[ -f "$work/prefix/include/safetrack/src/sim/simulator.h" ] ||
  fail "the core's headers are not installed under include/safetrack/"
[ ! -e "$work/prefix/include/safetrack/src/cli" ] ||
  fail "the command line's headers were installed"
cmake -S "$SOURCE_DIR/tests/consumer" -B "$work/build" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="${CONSUMER_FLAGS:-}" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; stop "the consumer did not configure"; }
cmake --build "$work/build" >"$work/build.log" 2>&1 ||
  { cat "$work/build.log"; stop "the consumer did not build"; }
mkdir "$work/out"
"$work/build/consumer" "$work/out" >/dev/null || stop "the consumer failed"
"$SAFETRACK" run --steps 40 --no-timing --no-gif --no-report -q \
  --out "$work/cli" || stop "safetrack run failed"
cmp "$work/out/trajectory.csv" "$work/cli/trajectory.csv" ||
  fail "the installed library's trajectory differs from safetrack run's"
for frame in frame_0040.png frame_0040_3d.png; do
  [ "$(head -c 8 "$work/out/$frame" | od -An -tx1 | tr -d ' ')" = \
    "89504e470d0a1a0a" ] || fail "$frame is not a PNG"
done
# The Python package, where a build with it installs it: imported from
# the prefix alone (not the build tree), its run equal to the CLI's.
if [ -n "${PYTHON:-}" ]; then
  case "$PYTHON_INSTALL_DIR" in
    /*) site="$PYTHON_INSTALL_DIR" ;;
    *) site="$work/prefix/$PYTHON_INSTALL_DIR" ;;
  esac
  [ -f "$site/safetrack/__init__.py" ] ||
    fail "the Python package is not installed in $site"
  (cd "$work" && PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$PYTHON" -c '
import sys, safetrack
assert safetrack.__file__.startswith(sys.argv[1]), safetrack.__file__
safetrack.simulate(steps=40).save(sys.argv[2])
' "$site" "$work/py") || fail "the installed Python package did not run"
  cmp "$work/py/trajectory.csv" "$work/cli/trajectory.csv" ||
    fail "the installed Python package's trajectory differs from safetrack run's"
fi
finish consumer_test
