#!/usr/bin/env bash
# Times `safetrack snapshot check` of a whole default run folder (240 steps,
# its 800 x 800 animation.gif, six figures, the CSVs and metrics) as a CI job
# runs it: against a copy of itself made by a second identical run (the
# passing case: the GIF's bytes are equal), and against a run of another seed
# (every file differs; with and without the diff figures). Prints the median
# wall time and peak memory of RUNS runs of each (default 7), measured with
# /usr/bin/time (Debian's `time` package).
#   bench/snapshot_check.sh [build-folder] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-7}
safetrack="$build/safetrack"
command -v /usr/bin/time >/dev/null || { echo "needs /usr/bin/time" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$safetrack" run -q --seed 4 --out "$work/golden"
"$safetrack" run -q --seed 4 --out "$work/same"
"$safetrack" run -q --seed 5 --out "$work/other"

# median CMD...: runs CMD $runs times; prints the median wall seconds and
# peak MiB.
median() {
  local times=() peaks=() i
  for ((i = 0; i < runs; i++)); do
    rm -rf "$work"/*.snapshot-diff
    /usr/bin/time -f '%e %M' -o "$work/time" "$@" >/dev/null 2>&1 || true
    read -r seconds kib < <(tail -n 1 "$work/time")
    times+=("$seconds")
    peaks+=("$kib")
  done
  local mid=$((runs / 2))
  printf '%6.2f s  %6.0f MiB' \
    "$(printf '%s\n' "${times[@]}" | sort -g | sed -n "$((mid + 1))p")" \
    "$(printf '%s\n' "${peaks[@]}" | sort -g | sed -n "$((mid + 1))p" | awk '{print $1 / 1024}')"
}

echo "snapshot check of a 240-step run folder with its 800 x 800 GIF (median of $runs)"
printf '  %-44s %s\n' "matching run (exit 0)" "$(median "$safetrack" snapshot check -q "$work/golden" "$work/same")"
printf '  %-44s %s\n' "another seed, --no-diff (exit 1)" "$(median "$safetrack" snapshot check -q --no-diff "$work/golden" "$work/other")"
printf '  %-44s %s\n' "another seed, diff figures written (exit 1)" "$(median "$safetrack" snapshot check -q "$work/golden" "$work/other")"
