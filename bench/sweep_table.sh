#!/usr/bin/env bash
# Times the report's table as a sweep: assets/sweeps/pr3-table.toml, 14 CEC
# configurations x 100 seeds = 1,400 closed-loop runs of 240 steps, from
# scratch into a temporary folder, REPEAT times (default 3), and prints each
# wall time and the median. The target is 30 s on the 2-core development
# machine. Not run by ctest.
#
#   bench/sweep_table.sh [SAFETRACK [REPEAT [sweep flags...]]]
#
# SAFETRACK defaults to build/safetrack; flags go to `safetrack sweep` (for
# example --jobs 1).
set -euo pipefail
cd "$(dirname "$0")/.."
safetrack=${1:-build/safetrack}
repeat=${2:-3}
shift $(($# < 2 ? $# : 2))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

times=()
for i in $(seq 1 "$repeat"); do
  start=$(date +%s.%N)
  "$safetrack" sweep assets/sweeps/pr3-table.toml --out "$work/$i" -q "$@"
  end=$(date +%s.%N)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')
  times+=("$seconds")
  rows=$(($(wc -l <"$work/$i/runs.csv") - 1))
  printf 'run %d: %d runs in %.2f s\n' "$i" "$rows" "$seconds"
done
median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
printf 'median of %d: %.2f s for 1,400 runs (%s cores, load %s)\n' "$repeat" \
  "$median" "$(nproc)" "$(cut -d' ' -f1 /proc/loadavg)"
