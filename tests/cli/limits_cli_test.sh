#!/usr/bin/env bash
# Small inputs that ask for huge work: each is refused up front (exit 2, a
# message saying what it would cost and which key allows more) or, where
# the cost no longer depends on the input's numbers, simply done. Every
# command runs under `prlimit --as` (address space) and a time limit, so a
# regression fails here instead of exhausting the machine.
set -u
source "$(dirname "$0")/cli_lib.sh"
craft="python3 $(dirname "$0")/craft_inputs.py"

# 3 GiB of address space: a run with its report and 3D still needs about
# 1 GiB of it (the GL driver reserves much it never touches).
limit_bytes=$((3 << 30))
limit_seconds=60
# AddressSanitizer reserves terabytes of address space for its shadow, so
# a sanitized binary (tests/sanitize.sh says so) is held to the same bound
# by its resident size instead.
if [ -n "${SAFETRACK_SANITIZER:-}" ]; then
  bounded=(env "ASAN_OPTIONS=${ASAN_OPTIONS:-}:hard_rss_limit_mb=$((limit_bytes >> 20))")
else
  bounded=(prlimit --as=$limit_bytes --)
fi

# limited CODE DESCRIPTION 'KEY WORDS' ARGS...: runs safetrack ARGS in a
# fresh folder under the limits; expects exit CODE, every key word (|
# separated) in stderr, and, for exit 2, no file left in the folder.
cases=0
limited() {
  local code=$1 what=$2 words=$3
  shift 3
  cases=$((cases + 1))
  local dir=$work/case$cases
  mkdir -p "$dir"
  local start=$SECONDS
  (cd "$dir" && "${bounded[@]}" timeout $limit_seconds \
    "$SAFETRACK" "$@" >"$work/stdout" 2>"$work/stderr")
  local actual=$? took=$((SECONDS - start))
  [ "$actual" -eq "$code" ] ||
    fail "$what: exit $actual, expected $code after $took s: $(head -c 400 "$work/stderr")"
  if [ -n "$words" ]; then
    local word list
    IFS='|' read -ra list <<<"$words"
    for word in "${list[@]}"; do
      grep -qF -- "$word" "$work/stderr" ||
        fail "$what: message lacks '$word': $(head -c 400 "$work/stderr")"
    done
  fi
  grep -qiE 'internal error|terminate called|bad_alloc|Segmentation' \
    "$work/stderr" && fail "$what: internal failure: $(head -c 300 "$work/stderr")"
  if [ "$code" -eq 2 ]; then
    local left
    left=$(find "$dir" -mindepth 1 | head -3)
    [ -z "$left" ] || fail "$what: left behind: $left"
  fi
}

fx=$work/fixtures
mkdir -p "$fx"
"$SAFETRACK" run --controller p --steps 12 --no-timing --size 64x64 \
  --out "$fx/run" -q || fail "fixture run"

# Animations: the cost is width x height x frames, stated before anything
# is simulated; the arena's extent no longer matters.
limited 0 "a 2e7 m arena at 64 px" "" \
  run --set 'arena.x_limits=[-1e7,1e7]' --steps 5 --size 64x64 --out a -q
limited 2 "a GIF of a million frames" \
  "animation.gif: 1000001 frames of 800 x 800 px|43 min|render.max_pixels" \
  run --steps 1000000 --no-report
limited 0 "the same with max_pixels raised, without the GIF" "" \
  run --steps 20 --set render.max_pixels=1e13 --no-gif --no-report --out b -q

# CEC: a horizon and iteration cap whose steps could take minutes.
limited 2 "CEC horizon 500, 1000 iterations" \
  "cec.max_step_seconds|horizon 500 with max_iterations 1000|time_budget_us" \
  run --set cec.horizon=500 --set cec.max_iterations=1000 --steps 3
limited 0 "the same held to a time budget" "" \
  run --set cec.horizon=500 --set cec.max_iterations=1000 \
  --set cec.time_budget_us=100000 --steps 2 --no-gif --no-report --out c -q

# Sweeps: cases x seeds against max_runs, before any run.
{
  printf 'name = "huge"\nseeds = 1000\nset = ["controller.kind=p"]\n'
  printf '[[grid]]\nkey = "p.k_v"\nvalues = ['
  for i in $(seq 1 100); do printf '0.%04d, ' "$i"; done
  printf '1.0]\n[[grid]]\nkey = "p.k_w"\nvalues = ['
  for i in $(seq 1 99); do printf '0.%04d, ' "$i"; done
  printf '1.0]\n'
} >"$fx/huge.toml"
limited 2 "a 10,100-case sweep" "huge.toml|more than 10000 cases" \
  sweep "$fx/huge.toml" --out s
sed -i 's/^values = \[0.0001.*0.0099, 1.0\]$/values = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]/' "$fx/huge.toml"
limited 2 "1,010 cases x 1,000 seeds" \
  "huge.toml|1010 cases x 1000 seeds are 1010000 runs|max_runs = 1000000" \
  sweep "$fx/huge.toml" --out s
# A shard of a sweep that raised max_runs: merging it needs as much.
printf 'name = "wide"\nmax_runs = 2000002\nseeds = 1000001\nset = ["controller.kind=p", "time.duration=1"]\n[[case]]\nname = "a"\n[[case]]\nname = "b"\n' \
  >"$fx/wide.toml"
"$SAFETRACK" sweep "$fx/wide.toml" --shard 0/1000000 --no-figures \
  --out "$fx/wide_shard" -q >/dev/null || fail "fixture shard of a wide sweep"
limited 2 "merging 2,000,002 runs" \
  "wide_shard|2000002 runs (2 cases x 1000001 seeds)|more than --max-runs 1000000" \
  merge "$fx/wide_shard" --out m
limited 2 "the same with --max-runs: on to the missing shards" \
  "1999999 of 2000002 runs are missing|no folder holds shard 1/1000000" \
  merge "$fx/wide_shard" --max-runs 3000000 --out m

# Images read by snapshot check: headers that promise gigabytes. GIFs are
# compared a frame at a time (two canvases, whatever the frame count), so
# 100 frames on an 8000 x 8000 canvas are simply compared: the copy without
# decoding, a GIF whose pixel is white instead of black frame by frame.
cp -r "$fx/run" "$fx/golden_gif"
cp -r "$fx/run" "$fx/fresh_gif"
$craft gif-canvas "$fx/golden_gif/animation.gif"
cp "$fx/golden_gif/animation.gif" "$fx/fresh_gif/animation.gif"
limited 0 "a 2 KB GIF of 100 frames on an 8000 x 8000 canvas, its copy" "" \
  snapshot check "$fx/golden_gif" "$fx/fresh_gif" --no-diff
$craft gif-canvas "$fx/fresh_gif/animation.gif" 1
limited 0 "the same GIF with white pixels for black (within tolerance)" "" \
  snapshot check "$fx/golden_gif" "$fx/fresh_gif" --no-diff
cp -r "$fx/run" "$fx/golden_png"
cp -r "$fx/run" "$fx/fresh_png"
$craft png-header "$fx/golden_png/figures/trajectory.png"
cp "$fx/golden_png/figures/trajectory.png" "$fx/fresh_png/figures/trajectory.png"
limited 2 "a 142-byte PNG that says 16384 x 16384" \
  "trajectory.png|8192 x 8192" \
  snapshot check "$fx/golden_png" "$fx/fresh_png" --no-diff

# Policy files: sized from the header before they are read.
gpi_grid=(--set 'gpi.error_points=[9,9]' --set gpi.heading_points=8
          --set gpi.lookahead_v_points=5 --set gpi.lookahead_w_points=5)
"$SAFETRACK" gpi "${gpi_grid[@]}" --out "$fx/small.policy" -q || fail "fixture policy"
cp "$fx/small.policy" "$fx/grown.policy"
truncate -s 8G "$fx/grown.policy"
limited 2 "an 8 GiB sparse policy file" "grown.policy|8589934592 bytes" \
  run --controller gpi "${gpi_grid[@]}" --policy "$fx/grown.policy"

# Surfaces: more values than a surface may have are refused as read; a
# large one is drawn thinned, at a cost that no longer grows with it.
{ echo "0 0"; yes 0 | head -n 16777217 | tr '\n' ' '; echo; } >"$fx/huge_surface.csv"
limited 2 "a surface of 16,777,217 values" \
  "huge_surface.csv:2|more than 16777216 values" \
  surface "$fx/huge_surface.csv" --out s.png
row=$(printf '0,1,%.0s' $(seq 1 1000))
yes "${row}0" | head -n 2000 >"$fx/large_surface.csv"
limited 0 "a 2001 x 2000 surface" "" \
  surface "$fx/large_surface.csv" --out s.png -q

[ "$cases" -ge 14 ] || fail "only $cases cases"
echo "limits_cli_test: $cases cases"
finish limits_cli_test
