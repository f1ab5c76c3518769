#!/usr/bin/env bash
# End-to-end checks of `safetrack snapshot`: exit codes 0 / 1 / 2, the
# report (step and column of a 1 mm change), diff figures, snapshot.toml,
# update, and a well-formed JUnit file. Needs SAFETRACK in the environment.
set -u
. "$(dirname "$0")/cli_lib.sh"

# A short run with a frame; copies of it changed in one way each.
"$SAFETRACK" run --controller p --steps 30 --seed 3 --no-timing --size 96x96 \
  --stride 5 --no-report --out "$work/golden" -q || fail "run"
rm -f "$work/golden/run.json"
"$SAFETRACK" render "$work/golden/trajectory.csv" --step 10 --size 160x160 \
  --out "$work/golden/frame.png" -q || fail "render"
copy() { rm -rf "$work/$1"; cp -r "$work/golden" "$work/$1"; }

expect_exit 0 "identical folders" -- "$SAFETRACK" snapshot check "$work/golden" "$work/golden"
expect_stdout "result: all 4 files match"
expect_exit 0 "flags before the folders" -- "$SAFETRACK" snapshot check --ignore 'v*' --set image.pixel_threshold=40 "$work/golden" "$work/golden"

# One state moved by 1 mm: exit 1, the report names the step and column.
copy moved
awk -F, 'BEGIN { OFS = "," } NR == 13 { $4 = sprintf("%.17g", $4 + 0.001) } { print }' \
  "$work/golden/trajectory.csv" >"$work/moved/trajectory.csv"
expect_exit 1 "1 mm moved" -- "$SAFETRACK" snapshot check "$work/golden" "$work/moved" --junit "$work/moved.xml"
expect_stdout "first divergence at step 11 in y"
grep -E '^ +y +0\.001 +11 +1\.85' "$work/stdout" >/dev/null || fail "no row for y at step 11: $(cat "$work/stdout")"
[ -f "$work/moved.snapshot-diff/trajectory.csv.overlay.png" ] || fail "no overlay figure"
[ -f "$work/moved.snapshot-diff/report.txt" ] || fail "no report.txt in the diff folder"
expect_exit 0 "1 mm within a wider tolerance" -- "$SAFETRACK" snapshot check "$work/golden" "$work/moved" --abs 0.002 --no-diff

# Timing only: a timed run of the same inputs passes.
"$SAFETRACK" run --controller p --steps 30 --seed 3 --size 96x96 --stride 5 \
  --out "$work/timed" -q || fail "timed run"
cp "$work/golden/frame.png" "$work/timed/"
expect_exit 0 "timing-only change" -- "$SAFETRACK" snapshot check "$work/golden" "$work/timed"
expect_exit 1 "timing compared when not ignored" -- "$SAFETRACK" snapshot check "$work/golden" "$work/timed" --set 'trajectory.ignore=[]' --no-diff

# A frame with the robot elsewhere fails, with a diff and a side-by-side.
copy robot
"$SAFETRACK" render "$work/golden/trajectory.csv" --step 14 --size 160x160 \
  --out "$work/robot/frame.png" -q
expect_exit 1 "robot moved in the frame" -- "$SAFETRACK" snapshot check "$work/golden/frame.png" "$work/robot/frame.png"
expect_stdout "of pixels differ by more than 48"
[ -f "$work/robot/frame.png.snapshot-diff/frame.png.side_by_side.png" ] || fail "no side-by-side"

# snapshot.toml next to the goldens sets the policy, and is validated.
printf '[image]\nmax_differing_fraction = 0.5\n' >"$work/golden/snapshot.toml"
expect_exit 0 "snapshot.toml loosens images" -- "$SAFETRACK" snapshot check "$work/golden/frame.png" "$work/robot/frame.png"
printf '[trajectory]\nabss = 1\n' >"$work/golden/snapshot.toml"
expect_exit 2 "unknown snapshot.toml key" -- "$SAFETRACK" snapshot check "$work/golden" "$work/golden"
expect_stderr "snapshot.toml:2:1: trajectory.abss: unknown key (did you mean 'trajectory.abs'?)"
rm "$work/golden/snapshot.toml"
expect_exit 2 "bad --set" -- "$SAFETRACK" snapshot check "$work/golden" "$work/golden" --set image.pixel_threshold=300
expect_stderr "image.pixel_threshold"

# Cannot compare: a missing file, different columns, an unreadable image.
copy missing
rm "$work/missing/metrics.json"
expect_exit 2 "missing file" -- "$SAFETRACK" snapshot check "$work/golden" "$work/missing"
expect_stderr "missing file: $work/missing/metrics.json"
[ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "more than one message: $(cat "$work/stderr")"
copy columns
cut -d, -f1-14 "$work/golden/trajectory.csv" >"$work/columns/trajectory.csv"
expect_exit 2 "different columns" -- "$SAFETRACK" snapshot check "$work/golden" "$work/columns"
expect_stderr "it has no column 'w_cmd'"
# Foreign trajectories: columns by name in any order; columns only one file
# has are refused, or with --allow-extra-columns reported and the common
# columns compared.
mkdir -p "$work/foreign"
printf 'x,y,theta,speed\n0,0,0,1\n1,0.5,0.1,1\n' >"$work/foreign/golden.csv"
printf 'theta,y,x\n0,0,0\n0.1,0.5,1.0000001\n' >"$work/foreign/reordered.csv"
printf 'theta,y,x,yaw\n0,0,0,5\n0.1,0.5,1.0000001,6\n' >"$work/foreign/extra.csv"
printf 'theta,y,x,yaw\n0,0,0,5\n0.1,0.7,1,6\n' >"$work/foreign/moved.csv"
expect_exit 2 "a column only in the golden" -- "$SAFETRACK" snapshot check "$work/foreign/golden.csv" "$work/foreign/reordered.csv"
expect_stderr "it has no column 'speed' (--allow-extra-columns"
expect_exit 0 "columns in another order, extra ones allowed" -- "$SAFETRACK" snapshot check \
  "$work/foreign/golden.csv" "$work/foreign/extra.csv" --allow-extra-columns
expect_stdout "3 common columns within tolerance (largest |Δ| 1e-07 in x); only in golden: speed; only in new: yaw"
expect_exit 1 "a common column moved" -- "$SAFETRACK" snapshot check \
  "$work/foreign/golden.csv" "$work/foreign/moved.csv" --set trajectory.allow_extra_columns=true --no-diff
expect_stdout "first divergence at step 1 in y"
expect_stdout "only in new: yaw (not compared)"

copy broken
echo "not a png" >"$work/broken/frame.png"
expect_exit 2 "unreadable image" -- "$SAFETRACK" snapshot check "$work/golden" "$work/broken"
expect_exit 2 "no golden" -- "$SAFETRACK" snapshot check "$work/nothing" "$work/golden"

# Update then check passes; timing data never reaches the golden.
printf '[image]\npixel_threshold = 40\n' >"$work/golden/snapshot.toml"
expect_exit 0 "update" -- "$SAFETRACK" snapshot update "$work/golden" "$work/timed"
expect_exit 0 "check after update" -- "$SAFETRACK" snapshot check "$work/golden" "$work/timed"
[ -f "$work/golden/snapshot.toml" ] || fail "update dropped snapshot.toml"
[ "$(awk -F, 'NR > 1 && $11 != ""' "$work/golden/trajectory.csv" | wc -l)" -eq 0 ] || fail "golden has solve_us values"
grep -q '"wall_s": null' "$work/golden/metrics.json" || fail "golden has wall_s"
ls -A "$work" | grep -q '\.update\.' && fail "update left a staging folder"
# Through a link to the golden folder: the folder is updated, the link kept.
ln -s "$work/golden" "$work/golden_link"
expect_exit 0 "update through a link" -- "$SAFETRACK" snapshot update "$work/golden_link" "$work/timed"
[ -L "$work/golden_link" ] || fail "update replaced the link to the golden folder"
[ -f "$work/golden/snapshot.toml" ] || fail "update through a link dropped snapshot.toml"
[ -e "$work/golden/.lock" ] && fail "update left its lock in the golden folder"
ls -A "$work" | grep -q '\.update\.' && fail "update through a link left a staging folder"

# The JUnit file: valid XML with the right counts.
if command -v python3 >/dev/null; then
  python3 - "$work/moved.xml" <<'PY' || fail "JUnit XML check"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
suite = root.find("testsuite")
cases = suite.findall("testcase")
assert root.tag == "testsuites", root.tag
assert suite.get("tests") == "4" and len(cases) == 4, suite.attrib
assert suite.get("failures") == "1" and suite.get("errors") == "0", suite.attrib
failed = [c.get("name") for c in cases if c.find("failure") is not None]
assert failed == ["trajectory.csv"], failed
assert "step 11" in cases[3].find("failure").get("message")
PY
else
  grep -q '<testsuites' "$work/moved.xml" && grep -q 'tests="4" failures="1" errors="0"' "$work/moved.xml" &&
    [ "$(grep -c '<testcase' "$work/moved.xml")" -eq 4 ] &&
    [ "$(grep -c '</testcase>' "$work/moved.xml")" -eq 1 ] || fail "JUnit structure"
fi

# Plain runs compare clean: a golden made from `safetrack run` as a new
# user runs it (timing on, GIF, figures, report), or stored from it by
# `snapshot update`, matches the same command run into another folder; the
# manifest (run.json: the command line, timing files' hashes) and the
# solve-time figure are not compared, nor stored. --include-timing compares
# timing too, and two timed runs then differ.
"$SAFETRACK" run --seed 4 --steps 60 --size 300x300 --out "$work/plain-a" -q || fail "plain run a"
"$SAFETRACK" run --seed 4 --steps 60 --size 300x300 --out "$work/plain-b" -q || fail "plain run b"
[ -e "$work/plain-a/run.json" ] && [ -e "$work/plain-a/figures/solve_time.png" ] ||
  fail "the plain run lacks run.json or the solve-time figure"
expect_exit 0 "a plain run against the same command's" -- \
  "$SAFETRACK" snapshot check "$work/plain-a" "$work/plain-b" --no-diff
expect_stdout "match"
"$SAFETRACK" snapshot update "$work/plain-golden" "$work/plain-a" -q ||
  fail "snapshot update from a plain run"
[ ! -e "$work/plain-golden/run.json" ] || fail "the golden stored run.json"
[ -z "$(ls "$work/plain-golden/figures" | grep solve_time)" ] ||
  fail "the golden stored the solve-time figure"
expect_exit 0 "the stored golden against a plain run" -- \
  "$SAFETRACK" snapshot check "$work/plain-golden" "$work/plain-b" --no-diff
expect_exit 1 "--include-timing between two timed runs" -- \
  "$SAFETRACK" snapshot check "$work/plain-a" "$work/plain-b" --no-diff \
  --include-timing
expect_stdout "solve_time"

# Replay: the stored golden (with the run's scenario.toml) replays step by
# step; a 1 % change of a cost weight fails at step 0, named; a golden
# without a scenario cannot be replayed (exit 2, saying so).
[ -f "$work/plain-golden/scenario.toml" ] || fail "snapshot update left out scenario.toml"
expect_exit 0 "replaying a stored golden" -- \
  "$SAFETRACK" snapshot replay "$work/plain-golden"
expect_stdout "every step matches"
expect_exit 1 "replaying with cec.Q 1 % higher" -- \
  "$SAFETRACK" snapshot replay "$work/plain-golden" --set cec.Q=101
expect_stdout "DIFFERS first at step 0 in v_cmd"
mkdir -p "$work/no-scenario"
cp "$work/plain-golden/trajectory.csv" "$work/no-scenario/"
expect_exit 2 "replaying without a scenario" -- \
  "$SAFETRACK" snapshot replay "$work/no-scenario"
expect_stderr "no scenario to replay with"

finish snapshot_cli_test
