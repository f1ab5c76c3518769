#!/usr/bin/env bash
# Ctrl-C end to end: SIGINT stops a sweep, a long run, a GIF, a report and
# a long CEC solve with exit code 130, leaves no file under a final name
# that is not complete, and a rerun of the interrupted sweep gives the same
# results as one that was never interrupted. They stop within a second on a quiet machine (see
# docs/cli.md); the bound asserted here is 5 s, so that a loaded CI machine does
# not fail the test while a command that ignores the signal (and would run
# for minutes) still does.
set -u
source "$(dirname "$0")/cli_lib.sh"
pid=
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$work"' EXIT

# interrupt_after CONDITION_COMMAND: waits (up to 20 s) until the condition
# holds, sends SIGINT to $pid, and sets $code and $stop_ms (how long the
# process took to exit after the signal).
# A background job of a script starts with SIGINT ignored until safetrack
# installs its handler; a signal sent before that (a slow start, under
# AddressSanitizer) would be lost, so the condition is looked at only once
# /proc says the handler is there (SigCgt has SIGINT's bit, 0x2).
handler_installed() {
  local mask
  mask=$(awk '/^SigCgt:/ { print $2 }' "/proc/$pid/status" 2>/dev/null)
  [ -n "$mask" ] && (((16#$mask & 2) != 0))
}

interrupt_after() {
  for _ in $(seq 1 1000); do
    handler_installed && eval "$1" && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.02
  done
  local sent
  sent=$(date +%s%N)
  kill -INT "$pid" 2>/dev/null
  wait "$pid"
  code=$?
  stop_ms=$((($(date +%s%N) - sent) / 1000000))
  pid=
}

cat >"$work/sweep.toml" <<'TOML'
name = "interrupted"
set = ["controller.kind=cec", "time.duration=600"]
seeds = 40
metrics = ["position_error_mean", "collisions"]

[[grid]]
key = "cec.horizon"
values = [4, 6, 8]
TOML

expect_exit 0 "uninterrupted sweep" -- "$SAFETRACK" sweep "$work/sweep.toml" --no-timing --no-figures --out "$work/whole" -q

"$SAFETRACK" sweep "$work/sweep.toml" --no-timing --no-figures --jobs 2 --out "$work/cut" -q 2>"$work/cut.err" &
pid=$!
interrupt_after '[ -f "$work/cut/records.log" ] && [ "$(wc -l <"$work/cut/records.log")" -ge 10 ]'
[ "$code" -eq 130 ] || fail "interrupted sweep: exit $code, expected 130 ($(cat "$work/cut.err"))"
[ "$stop_ms" -lt 5000 ] || fail "the sweep took $stop_ms ms to stop after SIGINT"
grep -qF "interrupted" "$work/cut.err" || fail "no 'interrupted' message: $(cat "$work/cut.err")"
[ -f "$work/cut/runs.csv" ] && fail "an interrupted sweep wrote runs.csv"
recorded=$(wc -l <"$work/cut/records.log")
[ "$recorded" -lt 120 ] || fail "the interrupt came after every run was recorded"
expect_exit 0 "resumed sweep" -- "$SAFETRACK" sweep "$work/sweep.toml" --no-timing --no-figures --out "$work/cut"
expect_stderr "of 120 runs already recorded"
cmp -s "$work/whole/runs.csv" "$work/cut/runs.csv" || fail "resumed runs.csv differs from an uninterrupted sweep"
cmp -s "$work/whole/summary.json" "$work/cut/summary.json" || fail "resumed summary.json differs"

# A long run (a million steps would take minutes) stops within a second and
# writes nothing under a final name.
"$SAFETRACK" run --steps 1000000 --controller cec --no-timing --no-gif --out "$work/long" -q 2>"$work/long.err" &
pid=$!
interrupt_after 'sleep 0.5; true'
[ "$code" -eq 130 ] || fail "interrupted run: exit $code, expected 130 ($(cat "$work/long.err"))"
[ "$stop_ms" -lt 5000 ] || fail "the run took $stop_ms ms to stop after SIGINT"
[ -z "$(ls -A "$work/long" 2>/dev/null)" ] || fail "an interrupted run left files: $(ls -A "$work/long")"

# Interrupted while drawing a long GIF: no animation.gif, no temporary file.
expect_exit 0 "a long run to draw" -- "$SAFETRACK" run --steps 3000 --controller p --no-timing --no-gif --no-report --out "$work/draw" -q
"$SAFETRACK" render "$work/draw/trajectory.csv" --out "$work/draw/slow.gif" --size 1600x1600 \
  --set render.max_pixels=1e10 -q 2>"$work/draw.err" &
pid=$!
interrupt_after 'sleep 1; true'
[ "$code" -eq 130 ] || fail "interrupted render: exit $code, expected 130 ($(cat "$work/draw.err"))"
[ "$stop_ms" -lt 5000 ] || fail "the render took $stop_ms ms to stop after SIGINT"
leftovers=$(ls -A "$work/draw" | grep -v -e '^trajectory.csv$' -e '^metrics.json$' -e '^scenario.toml$' -e '^run.json$')
[ -z "$leftovers" ] || fail "an interrupted render left: $leftovers"

# Interrupted while the report draws its figures: it stops, and writes no
# report.md, report.html or temporary file.
"$SAFETRACK" report "$work/draw" --out "$work/rep" --dpi 600 -q 2>"$work/rep.err" &
pid=$!
interrupt_after '[ -n "$(ls -A "$work/rep/figures" 2>/dev/null)" ]'
[ "$code" -eq 130 ] || fail "interrupted report: exit $code, expected 130 ($(cat "$work/rep.err"))"
[ "$stop_ms" -lt 5000 ] || fail "the report took $stop_ms ms to stop after SIGINT"
[ -e "$work/rep/report.md" ] || [ -e "$work/rep/report.html" ] &&
  fail "an interrupted report wrote its page"
find "$work/rep" -name '.*.tmp.*' | grep -q . && fail "an interrupted report left temporaries"

# The report interrupted at several points (it takes about 2 s at 600 dpi),
# counted from the moment its handler is installed: before its first
# figure, among the figures and near its end.
for delay in 0.05 0.4 0.9; do
  rm -rf "$work/rep"
  "$SAFETRACK" report "$work/draw" --out "$work/rep" --dpi 600 -q 2>"$work/rep.err" &
  pid=$!
  interrupt_after "sleep $delay; true"
  [ "$code" -eq 130 ] || fail "report interrupted after $delay s: exit $code, expected 130 ($(cat "$work/rep.err"))"
  [ "$stop_ms" -lt 5000 ] || fail "the report took $stop_ms ms to stop after SIGINT at $delay s"
  [ -e "$work/rep/report.md" ] || [ -e "$work/rep/report.html" ] &&
    fail "a report interrupted after $delay s wrote its page"
  find "$work/rep" -name '.*.tmp.*' 2>/dev/null | grep -q . &&
    fail "a report interrupted after $delay s left temporaries"
done

# A surface interrupted while its 32 MB CSV is read.
row=$(printf '0,1,%.0s' $(seq 1 2000))
yes "${row}0" | head -n 4000 >"$work/surface.csv"
"$SAFETRACK" surface "$work/surface.csv" --out "$work/surface.png" -q 2>"$work/surface.err" &
pid=$!
interrupt_after 'sleep 0.3; true'
[ "$code" -eq 130 ] || fail "interrupted surface: exit $code, expected 130 ($(cat "$work/surface.err"))"
[ "$stop_ms" -lt 5000 ] || fail "the surface took $stop_ms ms to stop after SIGINT"
[ -e "$work/surface.png" ] && fail "an interrupted surface wrote its PNG"

# Interrupted inside a long CEC solve (a 500-step horizon at up to 1,000
# iterations per solve, allowed past its step limit): the solvers see it
# between iterations.
for solver in normal_lm problem; do
  "$SAFETRACK" run --steps 3 --set cec.horizon=500 --set cec.max_iterations=1000 \
    --set cec.max_step_seconds=1e5 \
    --set cec.solver=$solver --no-gif --no-report --out "$work/cec_$solver" -q 2>"$work/cec.err" &
  pid=$!
  interrupt_after 'sleep 1; true'
  [ "$code" -eq 130 ] || fail "interrupted $solver solve: exit $code, expected 130 ($(cat "$work/cec.err"))"
  # Before the solvers looked, ceres::Solve took over 5 s to stop here.
  [ "$stop_ms" -lt 2500 ] || fail "the $solver solve took $stop_ms ms to stop after SIGINT"
done

finish interrupt_cli_test
