#!/usr/bin/env bash
# The two set-up commands of the README:
#   ./dev.sh run [safetrack run flags...]  install what is missing, build,
#                                          run the default scenario into out/
#   ./dev.sh test                          install what is missing, build,
#                                          run the whole test suite
# Works from a clean clone on Debian 12, as root or with sudo. The packages
# include the Python module's (pybind11, NumPy, pytest for its tests) and
# what the tests use besides the build: Slurm and munge (a real
# one-node cluster), poppler-utils (PDF text), Chromium (the HTML report),
# ffmpeg and Pillow (independent GIF decoders; never used at run time),
# clang, its runtime and llvm-symbolizer (tests/fuzz/run.sh, libFuzzer).
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  g++ make cmake pkg-config
  libeigen3-dev libceres-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev libfreetype-dev libgif-dev libpng-dev libharfbuzz-dev
  libosmesa6-dev libegl-dev libgl-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  slurm-wlm munge
  poppler-utils chromium ffmpeg python3-pil
  clang libclang-rt-14-dev llvm
)

install_missing() {
  local missing=() package
  for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}\n' "$package" 2>/dev/null |
      grep -q '^install ok installed$' || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  echo "dev.sh: installing ${missing[*]}"
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq \
    --no-install-recommends "${missing[@]}" >/dev/null
}

# require_all_ran LOG: with SAFETRACK_REQUIRE_ALL set, fails when the
# ctest output LOG lists tests that did not run (skipped ones included).
require_all_ran() {
  [ -n "${SAFETRACK_REQUIRE_ALL:-}" ] && [ "$SAFETRACK_REQUIRE_ALL" != 0 ] ||
    return 0
  if grep -q "tests did not run" "$1"; then
    echo "dev.sh: tests did not run, and SAFETRACK_REQUIRE_ALL is set:" >&2
    sed -n '/tests did not run/,$p' "$1" >&2
    return 1
  fi
}

# build [TARGET]: configures and builds TARGET (default: everything).
build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j "$(nproc)" ${1:+--target "$1"} -- \
    --no-print-directory -s
}

command=${1:-}
case "$command" in
  run)
    shift
    install_missing
    build safetrack
    ./build/safetrack run "$@"
    ;;
  test)
    install_missing
    build
    ctest --test-dir build --output-on-failure -j "$(nproc)" |
      tee build/ctest.log
    # Under SAFETRACK_REQUIRE_ALL (CI) a test that did not run fails too.
    require_all_ran build/ctest.log
    ;;
  *)
    echo "usage: ./dev.sh run [flags...] | ./dev.sh test" >&2
    exit 2
    ;;
esac
