#!/usr/bin/env bash
# The mistakes users make, one row each, across every entry point: command
# line flags, --set, scenario files, sweep files, trajectory CSVs, policy
# files, run folders, snapshot folders and snapshot.toml. Every row must end
# with exit code 2 and one clear message (at most a usage hint after it)
# holding the row's key words, and must leave no file behind: each row runs
# in an empty folder that is its working directory and output folder.
set -u
source "$(dirname "$0")/cli_lib.sh"

fx=$work/fixtures
mkdir -p "$fx"
# A short real run folder, and files derived from it.
"$SAFETRACK" run --controller p --steps 12 --seed 2 --no-timing --size 64x64 \
  --no-report --out "$fx/run" -q || fail "fixture run"
csv=$fx/run/trajectory.csv
head -1 "$csv" | cut -d, -f1-3 >"$fx/few_columns.csv"
awk -F, 'BEGIN { OFS = "," } NR == 3 { $3 = "abc" } { print }' "$csv" >"$fx/word.csv"
awk -F, 'BEGIN { OFS = "," } NR == 4 { $4 = "nan" } { print }' "$csv" >"$fx/nan.csv"
: >"$fx/empty.csv"
{ head -1 "$csv"; head -c 300000 /dev/zero | tr '\0' '1'; echo; } >"$fx/long_line.csv"
printf 'name = "x"\n[time\ndt = 0.5\n' >"$fx/syntax.toml"
printf '[time]\ndtt = 0.5\n' >"$fx/unknown_key.toml"
printf '[time]\ndt = "fast"\n' >"$fx/wrong_type.toml"
printf '[[obstacle]]\ncenter = [0.0, 0.0]\nradius = -1.0\n' >"$fx/negative_radius.toml"
printf '[cec]\nQ = [[1.0, 2.0], [2.0, 1.0]]\n' >"$fx/indefinite_q.toml"
printf '[reference]\nkind = "spiral"\n' >"$fx/bad_reference.toml"
printf 'name = "s"\nseeds = 2\nmetircs = ["collisions"]\n' >"$fx/sweep_unknown.toml"
printf 'name = "s"\nseeds = 0\n' >"$fx/sweep_seeds.toml"
printf 'name = "s"\nseeds = 2\nmetrics = ["speed"]\n' >"$fx/sweep_metric.toml"
printf 'name = "s"\nseeds = 2\n[[grid]]\nkey = "cec.horizn"\nvalues = [3]\n' >"$fx/sweep_grid.toml"
printf 'name = "s"\nseeds = 2\n[[case]]\nname = "a"\n[[case]]\nname = "a"\n' >"$fx/sweep_twice.toml"
printf 'name = "s"\nseeds = 2\nmetrics = ["collisions"]\n' >"$fx/sweep_good.toml"
printf 'GARBAGE, not a policy file\n' >"$fx/garbage.policy"
{ printf 'a'; for _ in $(seq 1 50000); do printf '.a'; done; printf ' = 1\n'; } >"$fx/deep.toml"
gpi_grid=(--set 'gpi.error_points=[9,9]' --set gpi.heading_points=8
          --set gpi.lookahead_v_points=5 --set gpi.lookahead_w_points=5)
"$SAFETRACK" gpi "${gpi_grid[@]}" --out "$fx/small.policy" -q || fail "fixture policy"
head -c 2000 "$fx/small.policy" >"$fx/truncated.policy"
cp "$fx/small.policy" "$fx/grown.policy"
truncate -s 8G "$fx/grown.policy"  # sparse: read whole it took two minutes
mkdir -p "$fx/not_a_run" "$fx/bad_metrics"
cp "$fx/run/"{trajectory.csv,scenario.toml} "$fx/bad_metrics/"
echo '{"collisions": ' >"$fx/bad_metrics/metrics.json"
cp -r "$fx/run" "$fx/golden_bad_toml"
printf '[image]\npixel_threshold = "high"\n' >"$fx/golden_bad_toml/snapshot.toml"
mkdir -p "$fx/golden_columns"
cut -d, -f1-10 "$csv" >"$fx/golden_columns/trajectory.csv"
mkdir -p "$fx/run_columns"
cp "$csv" "$fx/run_columns/trajectory.csv"
printf '1,2,3\n4,5\n' >"$fx/ragged.csv"

rows=0
# row DESCRIPTION 'KEY WORDS' ARGS...: runs safetrack ARGS in an empty
# folder; expects exit 2, every key word (separated by |) in stderr, one
# "safetrack: error:" line (its explanation may follow on more lines) and no
# file left behind.
row() {
  local what=$1 words=$2
  shift 2
  rows=$((rows + 1))
  local dir=$work/row$rows
  mkdir -p "$dir"
  (cd "$dir" && "$SAFETRACK" "$@" >"$work/stdout" 2>"$work/stderr")
  local code=$?
  [ "$code" -eq 2 ] || fail "row $rows ($what): exit $code, expected 2: $(head -c 300 "$work/stderr")"
  local word
  IFS='|' read -ra list <<<"$words"
  for word in "${list[@]}"; do
    grep -qF -- "$word" "$work/stderr" || fail "row $rows ($what): message lacks '$word': $(head -c 300 "$work/stderr")"
  done
  local errors
  errors=$(grep -c "^safetrack: error: " "$work/stderr")
  [ "$errors" -eq 1 ] || fail "row $rows ($what): $errors error messages: $(head -c 400 "$work/stderr")"
  grep -qiE 'internal error|terminate called|what\(\)|Aborted|Segmentation' "$work/stderr" &&
    fail "row $rows ($what): internal failure shown: $(head -c 300 "$work/stderr")"
  local left
  left=$(find "$dir" -mindepth 1 | head -3)
  [ -z "$left" ] || fail "row $rows ($what): left behind: $left"
}

# Command line flags.
row "unknown command" "frobnicate|run, render" frobnicate
row "unknown flag" "--fast" run --fast
row "unknown controller" "controller.kind|lqr" run --controller lqr
row "unknown noise stream" "noise.stream|loud" run --noise loud
row "image size zero" "--size|0x10" run --size 0x10
row "image size too large" "--size|8192" run --size 99999x10
row "image size below the scenario's" "--size|16|1x1" run --size 1x1
row "TOML nested too deep" "deep.toml:1|nested more than 64" run --scenario "$fx/deep.toml"
row "noise too large to simulate" "robot's pose|at step|noise.sigma" run --steps 5 --set 'noise.sigma=[1e308, 1e308, 1e308]'
row "period too short to simulate" "reference|step 0|period" run --steps 5 --set reference.period_s=1e-300
cp "$csv" "$fx/own_input.csv"
row "render over its own input" "--out|is the trajectory being drawn" render "$fx/own_input.csv" --step 0 --out "$fx/own_input.csv"
cmp -s "$csv" "$fx/own_input.csv" || fail "render overwrote its own input"
row "zero steps" "--steps|range 1 to 1000000" run --steps 0
row "too many steps" "--steps|1000000" run --steps 2000000
row "negative seed" "--seed" run --seed -1
row "report without runs" "runs is required" report
row "report dpi out of range" "--dpi" report "$fx/run" --dpi 5
row "render step out of range" "--step|0 to 12" render "$csv" --step 99 --out frame.png
row "NaN camera position" "--eye|finite|nan" render "$csv" --view 3d --step 1 --eye nan 0 0 --out frame.png
row "NaN frame rate" "--fps|finite|nan" render "$csv" --fps nan --out a.gif
row "NaN report resolution" "--dpi|finite" report "$fx/run" --dpi nan --out rep
printf '1,2\n3,nan\n' >"$fx/nan_surface.csv"
row "NaN in a surface" "nan_surface.csv:2|finite|nan" surface "$fx/nan_surface.csv" --out s.png
# Control characters in what a message quotes reach the terminal escaped.
row "escape sequence in a key" 'robot.\x1b[31mstart' run --set $'robot.\x1b[31mstart=1'
grep -q $'\x1b' "$work/stderr" && fail "a raw ESC reached the terminal"
row "sweep shard malformed" "--shard" sweep "$fx/sweep_good.toml" --shard 3/2 --out s
# --set overrides.
row "misspelt key" "cec.horizn|did you mean 'cec.horizon'" run --set cec.horizn=3
row "horizon zero" "cec.horizon|1 to 500|0" run --set cec.horizon=0
row "NaN sigma" "noise.sigma|finite|nan" run --set 'noise.sigma=[nan,0,0]'
row "start with two numbers" "robot.start" run --set 'robot.start=[1,2]'
row "assignment without =" "--set|key=value" run --set cec.horizon
row "unknown reference" "reference.kind|spiral" run --set reference.kind=spiral
row "render width too large" "render.width" run --set render.width=100000
row "duration too long" "time.duration|limit of 1000000" run --set time.duration=1e12
row "GPI grid too large" "gpi|GiB|limit" run --controller gpi --set 'gpi.error_points=[2001,2001]'
# Scenario files.
row "missing scenario" "nowhere.toml" run --scenario "$fx/nowhere.toml"
row "TOML syntax" "syntax.toml:2" run --scenario "$fx/syntax.toml"
row "unknown scenario key" "unknown_key.toml:2|time.dtt|did you mean 'time.dt'" run --scenario "$fx/unknown_key.toml"
row "wrong type" "wrong_type.toml:2|time.dt" run --scenario "$fx/wrong_type.toml"
row "negative radius" "negative_radius.toml|radius" run --scenario "$fx/negative_radius.toml"
row "indefinite Q" "indefinite_q.toml|cec.Q|positive definite" run --scenario "$fx/indefinite_q.toml"
row "unknown reference in a file" "bad_reference.toml:2|spiral" run --scenario "$fx/bad_reference.toml"
# Sweep files.
row "missing sweep file" "nowhere.toml" sweep "$fx/nowhere.toml" --out s
row "unknown sweep key" "sweep_unknown.toml:3|metircs|did you mean 'metrics'" sweep "$fx/sweep_unknown.toml" --out s
row "zero seeds" "sweep_seeds.toml:2|seeds" sweep "$fx/sweep_seeds.toml" --out s
row "unknown metric" "sweep_metric.toml:3|speed" sweep "$fx/sweep_metric.toml" --out s
row "bad grid key" "sweep_grid.toml|cec.horizn" sweep "$fx/sweep_grid.toml" --out s
row "duplicate case names" "sweep_twice.toml|a" sweep "$fx/sweep_twice.toml" --out s
row "figure metric not summarized" "--figure-metric|speed" sweep "$fx/sweep_good.toml" --figure-metric speed --out s
# Trajectory CSVs.
row "missing CSV" "nowhere.csv" render "$fx/nowhere.csv" --out a.gif
row "empty CSV" "empty.csv" render "$fx/empty.csv" --out a.gif
row "missing columns" "few_columns.csv:1|no column 'y'" render "$fx/few_columns.csv" --out a.gif
row "a word for a number" "word.csv:3|x" render "$fx/word.csv" --out a.gif
row "NaN position" "nan.csv:4|y" render "$fx/nan.csv" --out a.gif
row "line too long" "long_line.csv:2|long" render "$fx/long_line.csv" --out a.gif
# Policy files.
row "missing policy" "nowhere.policy" run --controller gpi --policy "$fx/nowhere.policy"
row "garbage policy" "garbage.policy" run --controller gpi --policy "$fx/garbage.policy"
row "truncated policy" "truncated.policy" run --controller gpi "${gpi_grid[@]}" --policy "$fx/truncated.policy"
row "policy of another problem" "small.policy" run --controller gpi --policy "$fx/small.policy"
row "policy larger than its grid" "grown.policy|8589934592 bytes|not the size the grid" run --controller gpi "${gpi_grid[@]}" --policy "$fx/grown.policy"
# Run folders.
row "report on a folder that is not a run" "not_a_run|no trajectory.csv" report "$fx/not_a_run"
row "report with corrupt metrics" "bad_metrics|metrics.json" report "$fx/bad_metrics" --out r
row "compare without --out" "--out" report "$fx/run" "$fx/run"
row "verify without a manifest" "not_a_run|no run.json" verify "$fx/not_a_run"
row "merge of a folder that is not a shard" "not_a_run" merge "$fx/not_a_run" --out m
# Snapshot folders.
row "missing golden folder" "nowhere" snapshot check "$fx/nowhere" "$fx/run"
row "bad snapshot.toml" "snapshot.toml|pixel_threshold" snapshot check "$fx/golden_bad_toml" "$fx/run" --no-diff
row "different columns" "trajectory.csv|columns" snapshot check "$fx/golden_columns" "$fx/run_columns" --no-diff
# Other inputs.
row "ragged surface CSV" "ragged.csv:2" surface "$fx/ragged.csv" --out s.png

[ "$rows" -ge 40 ] || fail "only $rows rows; the table should cover at least 40 mistakes"
echo "bad_inputs_test: $rows rows"
finish bad_inputs_test
