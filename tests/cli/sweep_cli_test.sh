#!/usr/bin/env bash
# End-to-end checks of `safetrack sweep` and `safetrack merge`: a sweep
# killed with SIGKILL resumes without rerunning or duplicating runs, shards
# from the Slurm array variables, merge refusals and exit codes, and the
# figures of whole sweeps (none for shards; merged ones byte-identical to a
# single run's). Needs SAFETRACK (the binary) in the environment.
set -u
source "$(dirname "$0")/cli_lib.sh"
# The lib's trap, plus the sweep a check may leave running.
pid=
cleanup() {
  [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

expect_exit 0 "sweep --help" -- "$SAFETRACK" sweep --help
for flag in --out --jobs --timing-jobs --seeds --shard --keep-runs --no-timing \
  --figure-seed --figure-metric --no-figures; do
  grep -qF -- "$flag" "$work/stdout" || fail "sweep --help does not list $flag"
done
expect_exit 0 "merge --help" -- "$SAFETRACK" merge --help
for flag in --figure-seed --figure-metric --no-figures; do
  grep -qF -- "$flag" "$work/stdout" || fail "merge --help does not list $flag"
done

# expect_figures FOLDER NAME...: FOLDER/figures/NAME.png, .svg and .pdf exist
# and are not empty.
expect_figures() {
  local folder=$1 name ext
  shift
  for name in "$@"; do
    for ext in png svg pdf; do
      [ -s "$folder/figures/$name.$ext" ] || fail "$folder/figures/$name.$ext was not written"
    done
  done
}

# 150 CEC runs of 120 steps, about 10 ms each on one thread. The time budget
# is lifted so that the results do not depend on the machine's load.
cat >"$work/kill.toml" <<'TOML'
name = "killed"
set = ["controller.kind=cec", "time.duration=60"]
seeds = 50
metrics = ["position_error_mean", "collisions"]

[[grid]]
key = "cec.horizon"
values = [4, 6, 8]
TOML

expect_exit 0 "uninterrupted sweep" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --out "$work/whole"
grep -qF "| horizon" "$work/stdout" && fail "axis name unexpected"
grep -qF "| cec.horizon=4 | 4 | 50 |" "$work/stdout" || fail "summary table not printed: $(cat "$work/stdout")"
# A column per grid axis, in runs.csv and summary.csv beside the case.
head -1 "$work/whole/runs.csv" | grep -q '^case,cec.horizon,seed,' || fail "runs.csv has no axis column: $(head -1 "$work/whole/runs.csv")"
grep -q '^cec.horizon=6,6,50,' "$work/whole/summary.csv" || fail "summary.csv lacks the axis value: $(head -3 "$work/whole/summary.csv")"
[ "$(wc -l <"$work/whole/runs.csv")" -eq 151 ] || fail "runs.csv should have a header and 150 rows"
expect_figures "$work/whole" metric_by_case-position_error_mean trajectories
ls "$work/whole/figures" | grep -q error_vs_time && fail "error_vs_time drawn without timing"
grep -qF "error_vs_time: not drawn" "$work/stdout" || fail "the missing error_vs_time is not explained: $(tail -3 "$work/stdout")"

# Kill a sweep with SIGKILL once it has recorded some runs, then resume it.
"$SAFETRACK" sweep "$work/kill.toml" --no-timing --jobs 1 --out "$work/killed" -q &
pid=$!
for _ in $(seq 1 400); do
  [ -f "$work/killed/records.log" ] && [ "$(wc -l <"$work/killed/records.log")" -ge 20 ] && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
pid=
recorded=$(wc -l <"$work/killed/records.log")
[ "$recorded" -ge 20 ] && [ "$recorded" -lt 150 ] || fail "the kill came at $recorded records; expected 20 to 149"
expect_exit 0 "resumed sweep" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --out "$work/killed"
grep -qF "$((150 - recorded)) runs in" "$work/stdout" || fail "resume should run $((150 - recorded)) runs: $(head -3 "$work/stdout")"
grep -qF "($recorded were already recorded)" "$work/stdout" || fail "resume did not keep the $recorded recorded runs: $(head -3 "$work/stdout")"
expect_stderr "resuming in $work/killed: $recorded of 150 runs already recorded"
cmp -s "$work/whole/runs.csv" "$work/killed/runs.csv" || fail "resumed runs.csv differs from an uninterrupted sweep"
cmp -s "$work/whole/summary.json" "$work/killed/summary.json" || fail "resumed summary.json differs"
# Columns case, cec.horizon, seed: one row per case and seed.
[ "$(cut -d, -f1,3 "$work/killed/runs.csv" | sort | uniq -d | wc -l)" -eq 0 ] || fail "duplicate rows after resuming"
[ "$(wc -l <"$work/killed/records.log")" -eq 150 ] || fail "records.log should hold 150 records"
expect_exit 0 "finished sweep again" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --out "$work/killed"
grep -qF "0 runs in" "$work/stdout" || fail "a finished sweep ran again"

# The shard defaults come from the Slurm array variables.
(cd "$work" && SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 "$SAFETRACK" sweep kill.toml --no-timing --seeds 4 -q) ||
  fail "sweep in a Slurm array task failed"
[ "$(wc -l <"$work/out/sweep-killed/shard-1-of-2/runs.csv")" -eq 7 ] || fail "shard 1/2 of 12 runs should have 6 rows"
expect_exit 0 "shard 0/2" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 4 --shard 0/2 --out "$work/s0"
grep -qF "no figures for a shard" "$work/stdout" || fail "a shard does not say it draws no figures"
[ -e "$work/s0/figures" ] && fail "a shard drew figures"
expect_exit 0 "merge" -- "$SAFETRACK" merge "$work/s0" "$work/out/sweep-killed/shard-1-of-2" --out "$work/merged" --figure-seed 3
expect_exit 0 "unsharded" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 4 --out "$work/four" --figure-seed 3 -q
cmp -s "$work/merged/summary.csv" "$work/four/summary.csv" || fail "merged summary differs from one run"
expect_figures "$work/merged" metric_by_case-position_error_mean trajectories
for file in metric_by_case-position_error_mean.png metric_by_case-position_error_mean.svg \
  metric_by_case-position_error_mean.pdf \
  trajectories.png trajectories.svg trajectories.pdf; do
  cmp -s "$work/merged/figures/$file" "$work/four/figures/$file" || fail "merged figures/$file differs from one run's"
done

# More seeds into a finished folder run only the new ones and end as the
# larger sweep from scratch; folders of other seed ranges merge into it.
expect_exit 0 "two seeds" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 2 --out "$work/grown" -q
expect_exit 0 "grown to four" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 4 --out "$work/grown" --figure-seed 3
expect_stderr "growing $work/grown from 2 seeds: 6 of 12 runs already recorded"
grep -qF "6 runs in" "$work/stdout" || fail "growing should run 6 runs: $(head -3 "$work/stdout")"
expect_exit 0 "seeds 3-4" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 3-4 --out "$work/upper" -q
for shard in 0 1; do
  expect_exit 0 "seeds 1-2 shard $shard" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 1-2 --shard $shard/2 --out "$work/lower$shard" -q
done
expect_exit 0 "merge seed ranges" -- "$SAFETRACK" merge "$work/upper" "$work/lower1" "$work/lower0" --out "$work/ranges" --figure-seed 3 -q
for file in runs.csv summary.csv summary.json summary.md summary.tex plan.json \
  figures/metric_by_case-position_error_mean.png figures/metric_by_case-position_error_mean.pdf \
  figures/trajectories.svg; do
  cmp -s "$work/grown/$file" "$work/four/$file" || fail "a grown sweep's $file differs from the larger sweep's"
  cmp -s "$work/ranges/$file" "$work/four/$file" || fail "merged seed ranges' $file differs from the larger sweep's"
done
expect_exit 2 "fewer seeds into a grown folder" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 2-4 --out "$work/grown"
expect_stderr "holds this sweep at seeds 1 ... 4, and this one leaves out seeds 1"
expect_exit 2 "merge overlapping seed ranges" -- "$SAFETRACK" merge "$work/upper" "$work/grown" --out "$work/never"
expect_stderr "seed ranges that overlap"
expect_exit 2 "bad seed range" -- "$SAFETRACK" sweep "$work/kill.toml" --seeds 5-3 --out "$work/never"
expect_stderr '--seeds: expected N (seeds 1 ... N) or FIRST-LAST'

# A timed sweep draws the error against controller time too; --no-figures
# draws nothing.
expect_exit 0 "timed sweep" -- "$SAFETRACK" sweep "$work/kill.toml" --seeds 2 --timing-jobs 1 --out "$work/timed" -q
expect_figures "$work/timed" metric_by_case-position_error_mean error_vs_time-position_error_mean trajectories
# The timing figure says how its times were measured.
pdftotext "$work/timed/figures/error_vs_time-position_error_mean.pdf" - | tr '\n' ' ' |
  grep -qF "times measured one run at a time" ||
  fail "the timing figure does not say how it was measured: $(pdftotext "$work/timed/figures/error_vs_time-position_error_mean.pdf" - | head -3)"
# --figure-metric is repeatable: a file per metric, named by it.
expect_exit 0 "two figure metrics" -- "$SAFETRACK" sweep "$work/kill.toml" --seeds 2 --out "$work/timed" -q \
  --figure-metric position_error_mean --figure-metric collisions
expect_figures "$work/timed" metric_by_case-position_error_mean metric_by_case-collisions \
  error_vs_time-collisions trajectories
# Paper sizes: a column is 252 pt wide; text stays text, its font embedded.
expect_exit 0 "column figures" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 2 --out "$work/column" -q \
  --figure-style column --text-as-text
pdfinfo "$work/column/figures/metric_by_case-position_error_mean.pdf" | grep -q "Page size: *252 x" ||
  fail "a column figure is not 252 pt wide: $(pdfinfo "$work/column/figures/metric_by_case-position_error_mean.pdf" | grep size)"
grep -q '<text' "$work/column/figures/metric_by_case-position_error_mean.svg" || fail "--text-as-text wrote no <text>"
pdftotext "$work/column/figures/metric_by_case-position_error_mean.pdf" - | grep -qF "mean position error (m)" ||
  fail "the PDF's axis title is not text"
pdffonts "$work/column/figures/metric_by_case-position_error_mean.pdf" | grep -q "DejaVuSans.* yes" ||
  fail "the PDF's font is not embedded: $(pdffonts "$work/column/figures/metric_by_case-position_error_mean.pdf")"
# The sweep file's [figures] table, the flags over it.
{ cat "$work/kill.toml"; printf '[figures]\nstyle = "page"\nwidth = "5in"\n'; } >"$work/styled.toml"
expect_exit 0 "styled sweep" -- "$SAFETRACK" sweep "$work/styled.toml" --no-timing --seeds 2 --out "$work/styled" -q
pdfinfo "$work/styled/figures/trajectories.pdf" | grep -q "Page size: *360 x" || fail "[figures] width = \"5in\" was not 360 pt"
expect_exit 0 "styled sweep, a flag over it" -- "$SAFETRACK" sweep "$work/styled.toml" --no-timing --seeds 2 \
  --out "$work/styled" -q --figure-width 89mm
pdfinfo "$work/styled/figures/trajectories.pdf" | grep -q "Page size: *253 x" || fail "--figure-width 89mm (252.3 pt, a page of whole points) did not win"
expect_exit 0 "sweep --no-figures" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 2 --no-figures --out "$work/bare" -q
[ -e "$work/bare/figures" ] && fail "--no-figures drew figures"

# Refusals: exit code 2 and one message naming the problem.
expect_exit 2 "merge with a shard missing" -- "$SAFETRACK" merge "$work/s0" --out "$work/never"
expect_stderr "6 of 12 runs are missing: case \"cec.horizon=4\" seed 2"
expect_exit 2 "merge a shard twice" -- "$SAFETRACK" merge "$work/s0" "$work/s0" --out "$work/never"
expect_stderr "in more than one folder"
expect_exit 2 "merge different sweeps" -- "$SAFETRACK" merge "$work/s0" "$work/timed" --out "$work/never"
expect_stderr "the folders hold different sweeps"
expect_stderr "timing differs (off there, on here: --no-timing)"
expect_exit 2 "merge a folder that is no sweep" -- "$SAFETRACK" merge "$work" --out "$work/never"
expect_stderr "no plan.json"
[ -e "$work/never" ] && fail "a refused merge wrote its output folder"
expect_exit 2 "another sweep into a folder" -- "$SAFETRACK" sweep "$work/kill.toml" --out "$work/whole"
expect_stderr "holds another sweep"
expect_exit 2 "fewer seeds into a folder" -- "$SAFETRACK" sweep "$work/kill.toml" --no-timing --seeds 3 --out "$work/whole"
expect_stderr "leaves out seeds 4 ... 50"
expect_exit 2 "bad figure metric" -- "$SAFETRACK" sweep "$work/kill.toml" --figure-metric position_error_rms --out "$work/never"
expect_stderr '--figure-metric: "position_error_rms" is not a summarized metric of sweep "killed" (it summarizes position_error_mean, collisions, or give "all")'
expect_exit 2 "bad figure seed" -- "$SAFETRACK" sweep "$work/kill.toml" --seeds 4 --figure-seed 5 --out "$work/never"
expect_stderr "--figure-seed: 5 is not a seed of sweep \"killed\" (seeds 1, 2, 3, 4)"
expect_exit 2 "merge with a bad figure metric" -- "$SAFETRACK" merge "$work/s0" "$work/out/sweep-killed/shard-1-of-2" --out "$work/never" --figure-metric nope
expect_stderr '--figure-metric: "nope"'
expect_exit 2 "bad figure width" -- "$SAFETRACK" sweep "$work/kill.toml" --figure-width 3furlongs --out "$work/never"
expect_stderr '--figure-width: expected a length such as 3.5in, 252pt, 8.9cm or 89mm, found "3furlongs"'
expect_exit 2 "tiny figure" -- "$SAFETRACK" sweep "$work/kill.toml" --figure-height 0.1in --out "$work/never"
expect_stderr '--figure-height: expected a length from 36 pt (0.5 in) to 2880 pt (40 in), found 0.1in'
expect_exit 2 "bad figure style" -- "$SAFETRACK" sweep "$work/kill.toml" --figure-style poster --out "$work/never"
expect_stderr "--figure-style"
{ cat "$work/kill.toml"; printf '[figures]\nx = "cec.horizn"\n'; } >"$work/badx.toml"
expect_exit 2 "unknown figure axis" -- "$SAFETRACK" sweep "$work/badx.toml" --out "$work/never"
expect_stderr 'badx.toml:10:5: figures.x: no column "cec.horizn" (the columns: cec.horizon); did you mean "cec.horizon"?'
{ cat "$work/kill.toml"; printf '[figures]\nfont_size = 2\n'; } >"$work/badfont.toml"
expect_exit 2 "tiny figure font" -- "$SAFETRACK" sweep "$work/badfont.toml" --out "$work/never"
expect_stderr 'badfont.toml:10:13: figures.font_size: expected points from 4 to 36, found 2'
expect_exit 2 "bad shard" -- "$SAFETRACK" sweep "$work/kill.toml" --shard 2/2 --out "$work/never"
expect_stderr "--shard: expected I/N"
printf 'name = "bad"\n[[case]]\nname = "x"\nset = ["cec.horizon=0"]\n' >"$work/bad.toml"
expect_exit 2 "bad override" -- "$SAFETRACK" sweep "$work/bad.toml" --out "$work/never"
expect_stderr "bad.toml:4:"
[ -e "$work/never" ] && fail "a refused sweep wrote its output folder"

# A case name with an escape sequence reaches the terminal escaped.
printf 'name = "esc"\nseeds = 1\nset = ["controller.kind=p", "time.duration=1"]\n[[case]]\nname = "\\u001b[31mred"\n' >"$work/esc.toml"
expect_exit 0 "a case name with ESC" -- "$SAFETRACK" sweep "$work/esc.toml" --no-figures --out "$work/esc"
grep -q $'\x1b' "$work/stdout" && fail "a raw ESC from a case name reached stdout"
expect_stdout '\x1b\[31mred'  # [ is escaped too: the summary is Markdown

# --keep-runs names each run's folder by its case, so a report of kept runs
# reads by case; summary.tex is written beside the other summaries.
cat >"$work/keep.toml" <<'TOML'
name = "keep"
seeds = 2
set = ["time.duration=10"]
metrics = ["position_error_mean", "collisions"]
baseline = "p"
[[case]]
name = "p"
set = ["controller.kind=p"]
[[case]]
name = "cec tight"
set = ["controller.kind=cec", "cec.margin=0.02"]
TOML
expect_exit 0 "keep runs" -- "$SAFETRACK" sweep "$work/keep.toml" --keep-runs --no-timing --no-figures --out "$work/keep"
for run in p-1 p-2 cec_tight-1 cec_tight-2; do
  [ -f "$work/keep/runs/$run/trajectory.csv" ] || fail "--keep-runs did not write runs/$run"
done
expect_exit 0 "report kept runs" -- "$SAFETRACK" report "$work/keep/runs/p-1" "$work/keep/runs/cec_tight-1" \
  --out "$work/keep-report" -q
grep -qF '# Comparison: p-1 vs cec\_tight-1' "$work/keep-report/report.md" || fail "kept runs are not named by case: $(head -1 "$work/keep-report/report.md")"
grep -q 'begin{tabular}' "$work/keep/summary.tex" || fail "no summary.tex"

# `report SWEEP_DIR`: the sweep's page, its summary rows the ones summary.md
# has, its figures, and links to the kept runs (relative to where the page
# is); shards, mixed inputs and run-only flags are refused.
expect_exit 0 "report a sweep" -- "$SAFETRACK" report "$work/keep"
expect_stdout "safetrack report: sweep keep (4 of 4 runs)"
grep -F '| p |' "$work/keep/summary.md" | head -1 >"$work/row"
grep -qF "$(cut -d'|' -f4 "$work/row")" "$work/keep/report.md" || fail "the page lacks summary.md's numbers: $(cat "$work/row")"
grep -qF '## Summary' "$work/keep/report.md" || fail "no summary section"
grep -qF '| collisions = 0 |' "$work/keep/report.md" || fail "no collision-free share in the page"
grep -qF '[runs/cec\_tight-2](runs/cec_tight-2/)' "$work/keep/report.md" || fail "no link to a kept run: $(grep -F runs/ "$work/keep/report.md" | head -3)"
grep -qF 'href="runs/p-1/"' "$work/keep/report.html" || fail "report.html does not link the kept runs"
grep -qF 'data:image/png;base64,' "$work/keep/report.html" || fail "report.html has no figures"
# With a baseline, the paired differences from it are a figure too.
for name in metric_by_case-position_error_mean difference_from_baseline-position_error_mean trajectories; do
  [ -s "$work/keep/figures/$name.png" ] || fail "the sweep page drew no $name"
  grep -qF "figures/$name.png" "$work/keep/report.md" || fail "report.md does not show $name"
done
grep -qF "dashed line at zero" "$work/keep/report.md" || fail "no caption for the differences from the baseline"
expect_exit 0 "report a sweep elsewhere" -- "$SAFETRACK" report "$work/keep" --out "$work/keep-page" --no-figures -q
grep -qF '(../keep/runs/p-1/)' "$work/keep-page/report.md" || fail "links are not relative to the page: $(grep -F runs/ "$work/keep-page/report.md" | head -2)"
[ -e "$work/keep-page/figures" ] && fail "--no-figures drew figures"
mkdir "$work/unfinished"
cp "$work/whole/plan.json" "$work/unfinished/"
head -10 "$work/whole/records.log" >"$work/unfinished/records.log"
expect_exit 0 "report an unfinished sweep" -- "$SAFETRACK" report "$work/unfinished" --no-figures -q
grep -qF "150 runs, of which 10 are recorded: the sweep is not finished" "$work/unfinished/report.md" || fail "an unfinished sweep's page does not say so: $(sed -n 3p "$work/unfinished/report.md")"
expect_exit 2 "report a shard" -- "$SAFETRACK" report "$work/s0" --out "$work/never"
expect_stderr "holds shard 0/2 of sweep \"killed\"; \`safetrack merge\` its shards"
expect_exit 2 "report a sweep with a run" -- "$SAFETRACK" report "$work/keep" "$work/keep/runs/p-1" --out "$work/never"
expect_stderr "a sweep's folder is reported alone"
expect_exit 2 "report a sweep with --label" -- "$SAFETRACK" report "$work/keep" --label x --out "$work/never"
expect_stderr "are for runs and trajectories, not for a sweep's folder"
expect_exit 2 "report runs with --figure-metric" -- "$SAFETRACK" report "$work/keep/runs/p-1" --figure-metric collisions --out "$work/never"
expect_stderr "are for a sweep's folder, not for runs"
expect_exit 2 "report a sweep, bad metric" -- "$SAFETRACK" report "$work/keep" --figure-metric nope --out "$work/never"
expect_stderr '--figure-metric: "nope" is not a summarized metric of sweep "keep"'
[ -e "$work/never" ] && fail "a refused report wrote its output folder"

finish sweep_cli_test
