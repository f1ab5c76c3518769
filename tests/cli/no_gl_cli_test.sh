#!/usr/bin/env bash
# safetrack built without OpenGL (the safetrack_without_gl test binary: the
# same command line, linked without safetrack::gl): a run and its report
# work, the report says why it has no 3D view, and everything that asks for
# the 3D view is refused with exit 2, one message and nothing written.
set -u
source "$(dirname "$0")/cli_lib.sh"
st=$SAFETRACK

expect_exit 0 "a run" -- "$st" run --steps 6 --no-timing -q --out "$work/run"
for file in trajectory.csv metrics.json animation.gif report.md report.html \
  figures/trajectory.png; do
  [ -f "$work/run/$file" ] || fail "the run has no $file"
done
[ -e "$work/run/figures/view3d.png" ] && fail "a 3D view without OpenGL"
grep -qF "built without OpenGL" "$work/run/report.md" ||
  fail "report.md does not say why the 3D view is missing"

message="built without OpenGL"
expect_exit 2 "run --view 3d" -- "$st" run --steps 6 --no-timing -q \
  --view 3d --out "$work/run3d"
expect_stderr "$message"
[ -e "$work/run3d" ] && fail "run --view 3d wrote $(ls "$work/run3d")"
expect_exit 2 "render --view 3d" -- "$st" render "$work/run/trajectory.csv" \
  --view 3d --step 3 --out "$work/frame.png"
expect_stderr "$message"
[ -e "$work/frame.png" ] && fail "render --view 3d wrote a frame"
printf '1,2\n3,4\n' >"$work/grid.csv"
expect_exit 2 "surface" -- "$st" surface "$work/grid.csv" --out "$work/s.png"
expect_stderr "$message"
[ -e "$work/s.png" ] && fail "surface wrote a figure"

finish no_gl_cli_test
