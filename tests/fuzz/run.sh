#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang++, -DSAFETRACK_FUZZ=ON,
# with ASan and UBSan) in build-fuzz/ and runs each for SECONDS (default 60)
# on a temporary copy of its seed corpus, so tests/fuzz/corpus/ is never
# written to. Exits non-zero if any fuzzer finds a crash, leak, undefined
# behaviour, timeout or out-of-memory input, and prints the reproducer's
# path; findings are kept in build-fuzz/findings/. A finding, once fixed,
# becomes a case in the unit test of its parser.
#   tests/fuzz/run.sh [SECONDS]
# JOBS (default 2) sets the build parallelism.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
jobs=${JOBS:-2}
build="build-fuzz"
fuzz=tests/fuzz
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: tests/fuzz/run.sh [SECONDS]" >&2
  exit 2
fi

start=$SECONDS
# Only the fuzzers and the seed generator are built: no tests, no binary.
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSAFETRACK_FUZZ=ON \
  -DSAFETRACK_BUILD_TESTS=OFF -DSAFETRACK_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target safetrack_fuzzers -- \
  --no-print-directory -s
echo "run.sh: build took $((SECONDS - start)) s"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings=$build/findings
mkdir -p "$findings"
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:print_stacktrace=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

# fuzzer name, its longest input in bytes (the seeds are below it; TOML and
# CSV files of a few KB already reach every key), its dictionary.
targets=(
  "scenario 16384 toml.dict"
  "sweep 16384 toml.dict"
  "trajectory_csv 16384 trajectory_csv.dict"
  "trajectory_import 16384 trajectory_csv.dict"
  "gpi_policy 4096 -"
  "plan_json 65536 -"
  "records_log 16384 -"
  "run_json 8192 -"
  "image 65536 -"
  "surface_csv 16384 -"
)
failed=()
for target in "${targets[@]}"; do
  read -r name max_len dict <<<"$target"
  corpus=$work/$name
  mkdir -p "$corpus"
  cp "$fuzz/corpus/$name"/* "$corpus"/
  # Policy seeds must carry the current problem hash: written afresh.
  if [ "$name" = gpi_policy ]; then
    "$build/$fuzz/gpi_policy_seeds" "$corpus"
  fi
  flags=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048
         -max_len="$max_len" -print_final_stats=1
         -artifact_prefix="$findings/$name-")
  [ "$dict" = - ] || flags+=(-dict="$fuzz/$dict")
  log=$findings/$name.log
  # Reproducers of an earlier run were printed then; only new ones count.
  rm -f "$findings/$name"-*
  start=$SECONDS
  status=0
  "$build/$fuzz/${name}_fuzzer" "${flags[@]}" "$corpus" >"$log" 2>&1 ||
    status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" |
    grep -o '[0-9]*$' || echo "?")
  echo "run.sh: ${name}_fuzzer ran $((SECONDS - start)) s, $runs inputs," \
    "exit status $status"
  reproducers=("$findings/$name"-*)
  if [ "$status" -ne 0 ] || [ -e "${reproducers[0]}" ]; then
    failed+=("$name")
    grep -E '^==[0-9]+==ERROR|^SUMMARY|runtime error|what\(\)' "$log" |
      head -5 || true
    for reproducer in "${reproducers[@]}"; do
      if [ -e "$reproducer" ]; then echo "  reproducer: $reproducer"; fi
    done
    echo "  reproduce: $build/$fuzz/${name}_fuzzer REPRODUCER (log: $log)"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run.sh: findings in ${failed[*]}" >&2
  exit 1
fi
echo "run.sh: no findings"
