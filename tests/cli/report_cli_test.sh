#!/usr/bin/env bash
# End-to-end checks of run reports: `safetrack run` writes one by default
# (figures/*.{png,svg,pdf}, report.md, report.html) and `--no-report` none;
# `safetrack report` rebuilds it byte for byte and compares runs; bad run
# folders end with one message, exit code 2 and nothing written; text from
# input files cannot inject markup. Needs SAFETRACK (the binary).
set -u
. "$(dirname "$0")/cli_lib.sh"

# Short runs with a small GIF keep this test fast.
short=(--no-timing --steps 40 --size 96x96 -q)

# The figure names report.md links, one per line.
figure_names() {
  grep -o 'figures/[a-z0-9_]*\.png' "$1/report.md" | sed 's|figures/||; s|\.png$||'
}

# Checks the report files of folder $1 and that each figure named in its
# report.md exists in all three formats with the right signature (the
# OpenGL figures, view3d and gpi_surface, in PNG only).
check_report() {
  local folder=$1 name count=0
  for file in report.md report.html; do
    [ -s "$folder/$file" ] || fail "$folder: no $file"
  done
  for name in $(figure_names "$folder"); do
    count=$((count + 1))
    head -c 8 "$folder/figures/$name.png" | grep -q PNG || fail "$folder/figures/$name.png is not a PNG"
    case $name in view3d | gpi_surface)
      [ -e "$folder/figures/$name.svg" ] && fail "$folder/figures/$name.svg: the OpenGL figures are PNG only"
      continue ;;
    esac
    grep -q '<svg' "$folder/figures/$name.svg" 2>/dev/null || fail "$folder/figures/$name.svg is not an SVG"
    head -c 5 "$folder/figures/$name.pdf" 2>/dev/null | grep -q '%PDF' || fail "$folder/figures/$name.pdf is not a PDF"
    grep -qF "href=\"figures/$name.svg\"" "$folder/report.html" || fail "$folder/report.html does not link $name.svg"
  done
  [ "$count" -ge 4 ] || fail "$folder/report.md names $count figures, expected at least 4"
  # Self-contained: every figure and the GIF embedded, nothing fetched.
  [ "$(grep -o 'src="data:image/png;base64,' "$folder/report.html" | wc -l)" -eq "$count" ] ||
    fail "$folder/report.html does not embed each of its $count figures"
  grep -qE 'src="(https?:|file:|//|figures/)' "$folder/report.html" && fail "$folder/report.html loads an outside resource"
  grep -qi '<script' "$folder/report.html" && fail "$folder/report.html has a script"
  ls -A "$folder" "$folder/figures" | grep -q '\.tmp\.' && fail "$folder: temporary files left behind"
}

# `run` writes the report by default.
expect_exit 0 "run writes a report" -- "$SAFETRACK" run "${short[@]}" --out "$work/cec"
check_report "$work/cec"
[ -f "$work/cec/figures/view3d.png" ] || fail "the report has no 3D view"
grep -qF 'figures/view3d.png' "$work/cec/report.md" || fail "report.md does not show the 3D view"
grep -q 'src="data:image/gif;base64,' "$work/cec/report.html" || fail "report.html does not embed animation.gif"
grep -qF '](animation.gif)' "$work/cec/report.md" || fail "report.md does not show animation.gif"
grep -qF '| `controller.kind` | cec |' "$work/cec/report.md" || fail "report.md lacks the controller: $(cat "$work/cec/report.md")"
grep -qF '| `position_error_mean` | m |' "$work/cec/report.md" || fail "report.md lacks the metrics with units"

# `report` rebuilds the same bytes from the folder.
mkdir "$work/before"
cp -r "$work/cec/report.md" "$work/cec/report.html" "$work/cec/figures" "$work/before/"
expect_exit 0 "report rebuilds" -- "$SAFETRACK" report "$work/cec"
expect_stdout "report.html"
for file in report.md report.html $(cd "$work/before" && ls figures/*); do
  cmp -s "$work/before/$file" "$work/cec/$file" || fail "$file differs after safetrack report"
done

# --no-report writes none of it.
expect_exit 0 "run --no-report" -- "$SAFETRACK" run "${short[@]}" --no-report --out "$work/bare"
for file in report.md report.html figures; do
  [ -e "$work/bare/$file" ] && fail "--no-report wrote $file"
done
[ -s "$work/bare/animation.gif" ] || fail "--no-report skipped the GIF too"

# Comparing P and CEC: side-by-side columns, each run's GIF, figures in --out.
expect_exit 0 "run p" -- "$SAFETRACK" run "${short[@]}" --controller p --no-report --out "$work/p"
expect_exit 0 "compare" -- "$SAFETRACK" report "$work/p" "$work/cec" --out "$work/cmp" -q
check_report "$work/cmp"
grep -qF '| metric | unit | p | cec |' "$work/cmp/report.md" || fail "comparison lacks side-by-side metric columns"
grep -qF '| **`controller.kind`** ≠ | p | cec |' "$work/cmp/report.md" || fail "comparison lacks both controllers, marked as differing"
grep -qF '| `noise.seed` |' "$work/cmp/report.md" || fail "a row the runs share is marked as differing"
grep -q '<tr class="changed"' "$work/cmp/report.html" || fail "report.html does not mark the rows that differ"
grep -qF '](../p/animation.gif)' "$work/cmp/report.md" || fail "comparison does not link p's GIF relatively"
grep -qF '](../cec/animation.gif)' "$work/cmp/report.md" || fail "comparison does not link cec's GIF relatively"
[ "$(grep -o 'src="data:image/gif;base64,' "$work/cmp/report.html" | wc -l)" -eq 2 ] ||
  fail "comparison does not embed both GIFs"
[ -e "$work/p/report.md" ] && fail "comparing wrote into a run folder"
# Equal folder names get distinct labels.
mkdir -p "$work/x/cec"
cp "$work/cec/trajectory.csv" "$work/cec/metrics.json" "$work/cec/scenario.toml" "$work/x/cec/"
expect_exit 0 "equal names" -- "$SAFETRACK" report "$work/cec" "$work/x/cec" --out "$work/same" -q
grep -qF '| metric | unit | cec | cec (2) |' "$work/same/report.md" || fail "equal folder names are not told apart"

# --dpi scales the PNG figures (the width is bytes 17-20 of the PNG).
png_width() { od -An -tu1 -j16 -N4 "$1" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}'; }
expect_exit 0 "dpi" -- "$SAFETRACK" report "$work/cec" --dpi 75 --out "$work/lowres" -q
name=$(figure_names "$work/cec" | head -1)
[ "$(png_width "$work/lowres/figures/$name.png")" -lt "$(png_width "$work/cec/figures/$name.png")" ] ||
  fail "--dpi 75 did not give smaller PNGs"
expect_exit 2 "bad dpi" -- "$SAFETRACK" report "$work/cec" --dpi 0 --out "$work/never"
# Paper sizes for run reports too: every figure a column wide, SVG text kept
# as text; without a style the figures are as before (the run's own).
expect_exit 0 "column report" -- "$SAFETRACK" report "$work/cec" --figure-style column --text-as-text \
  --out "$work/column" -q
for pdf in "$work"/column/figures/*.pdf; do
  pdfinfo "$pdf" | grep -q "Page size: *252 x" || fail "$pdf is not a column wide: $(pdfinfo "$pdf" | grep size)"
done
grep -q '<text' "$work/column/figures/$name.svg" || fail "--text-as-text wrote no <text> in $name.svg"
grep -q '<text' "$work/cec/figures/$name.svg" && fail "a report without --text-as-text wrote <text>"
expect_exit 0 "wide report" -- "$SAFETRACK" report "$work/cec" --figure-width 7in --figure-height 3in \
  --font-size 10 --out "$work/wide" -q
pdfinfo "$work/wide/figures/$name.pdf" | grep -q "Page size: *504 x 216" ||
  fail "--figure-width 7in --figure-height 3in: $(pdfinfo "$work/wide/figures/$name.pdf" | grep size)"
expect_exit 2 "bad report width" -- "$SAFETRACK" report "$work/cec" --figure-width wide --out "$work/never"
expect_stderr '--figure-width: expected a length such as 3.5in'
expect_exit 2 "bad report style" -- "$SAFETRACK" report "$work/cec" --figure-style poster --out "$work/never"
expect_exit 2 "tiny report font" -- "$SAFETRACK" report "$work/cec" --font-size 1 --out "$work/never"

# A copy of a run folder's inputs (no report) in $2.
inputs_of() {
  mkdir -p "$2"
  cp "$1/trajectory.csv" "$1/metrics.json" "$1/scenario.toml" "$1/plan.csv" "$1/animation.gif" "$2/"
}

# Bad run folders: exit 2, one line naming the folder and file, nothing written.
expect_refused() {
  local what=$1 message=$2
  shift 2
  expect_exit 2 "$what" -- "$SAFETRACK" report "$@"
  expect_stderr "$message"
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "$what: not one line: $(cat "$work/stderr")"
}
inputs_of "$work/cec" "$work/notraj"
rm "$work/notraj/trajectory.csv"
expect_refused "no trajectory.csv" "$work/notraj: no trajectory.csv (is this a safetrack run folder?)" "$work/notraj"
inputs_of "$work/cec" "$work/badjson"
printf '{"starter_error": 12.5,\n "collisions": ' >"$work/badjson/metrics.json"
expect_refused "corrupt metrics.json" "$work/badjson/metrics.json: not valid JSON" "$work/badjson"
printf '[1, 2]\n' >"$work/notobject.json"
inputs_of "$work/cec" "$work/array"
cp "$work/notobject.json" "$work/array/metrics.json"
expect_refused "metrics.json not an object" "$work/array/metrics.json: expected a JSON object" "$work/array"
touch "$work/plainfile"
expect_refused "a file without --out" "$work/plainfile: a trajectory file; give --out DIR for its report" "$work/plainfile"
expect_refused "an empty file" "$work/plainfile: empty file" "$work/plainfile" --out "$work/never"
expect_refused "no such folder" "$work/nowhere: no such file or folder" "$work/nowhere"
expect_refused "compare with a bad folder" "$work/badjson/metrics.json: not valid JSON" \
  "$work/cec" "$work/badjson" --out "$work/neverc"
expect_refused "compare without --out" "comparing several runs needs --out" "$work/cec" "$work/p"
for folder in notraj badjson array; do
  for file in report.md report.html figures; do
    [ -e "$work/$folder/$file" ] && fail "$folder: a refused report wrote $file"
  done
done
[ -e "$work/neverc" ] && fail "a refused comparison created its output folder"
[ -e "$work/never" ] && fail "a refused --dpi created its output folder"

# A trajectory from elsewhere: the figures its data supports, the metrics it
# gives and nothing invented. An ellipse around (10, 5) with time and x, y
# only: no reference, controls or world.
awk 'BEGIN { print "time,x,y,battery"; for (k = 0; k < 120; k++) { t = 0.1 * k;
  printf "%.1f,%.6f,%.6f,%.3f\n", t, 10 + 8 * cos(0.3 * t), 5 + 3 * sin(0.3 * t), 12 - 0.01 * t } }' >"$work/ellipse.csv"
expect_exit 0 "report of a foreign CSV" -- "$SAFETRACK" report "$work/ellipse.csv" --out "$work/foreign" -q
[ "$(figure_names "$work/foreign" | tr '\n' ' ')" = "trajectory motion " ] ||
  fail "a trajectory without reference, controls or world should have the trajectory and motion figures: $(figure_names "$work/foreign")"
md="$work/foreign/report.md"
grep -qF '# Trajectory report: ellipse' "$md" || fail "the report is not named by the file: $(head -1 "$md")"
grep -qF '| `reference` | none |' "$md" || fail "the data table does not say there is no reference"
grep -qF '| `heading` | from the direction of motion |' "$md" || fail "the data table does not say where heading came from"
grep -qF '| `other columns` | battery |' "$md" || fail "the data table does not list the extra column"
grep -q '`not in the data`.*collisions.*clipped\\_steps' "$md" || fail "unmeasured metrics are not named: $(grep 'not in' "$md")"
grep -qE '\| `(collisions|clipped_steps|min_clearance|position_error_mean)` \|' "$md" &&
  fail "a metric the data cannot give has a value"
grep -qE 'controller\.kind|cec' "$md" && fail "the report of a foreign trajectory mentions CEC settings"
grep -qF 'No world was given' "$md" || fail "the trajectory caption does not say there is no world"
grep -qF 'No 3D view' "$md" || fail "the report does not say why there is no 3D view"
check_figures_of() {
  for name in "$@"; do
    head -c 5 "$work/foreign/figures/$name.pdf" | grep -q '%PDF' || fail "no $name.pdf"
    grep -q '<svg' "$work/foreign/figures/$name.svg" || fail "no $name.svg"
  done
}
check_figures_of trajectory motion
# The same data as a TUM file reads the same poses; its report has them.
awk -F, 'NR > 1 { printf "%s %s %s 0 0 0 0 1\n", $1, $2, $3 }' "$work/ellipse.csv" >"$work/ellipse.tum"
expect_exit 0 "report of a TUM file" -- "$SAFETRACK" report "$work/ellipse.tum" --out "$work/tum" -q
grep -qF '| `source` | ellipse.tum (tum), 120 samples |' "$work/tum/report.md" || fail "the TUM file is not described"

# A safetrack run's trajectory without the requested controls, with its
# scenario: errors, clearance and collisions measured, clipping not claimed
# (what sat on a bound is counted instead).
cut -d, -f1-10 "$work/cec/trajectory.csv" >"$work/nocmd.csv"
expect_exit 0 "report without requests" -- "$SAFETRACK" report "$work/nocmd.csv" \
  --scenario "$work/cec/scenario.toml" --label mine --out "$work/nocmd" -q
md="$work/nocmd/report.md"
for name in trajectory tracking_error controls clearance; do
  figure_names "$work/nocmd" | grep -qx "$name" || fail "a trajectory with reference, controls and world lacks $name"
done
grep -qF '| metric | unit | mine |' "$md" || fail "--label does not name the run"
grep -qF '| `position_error_mean` | m |' "$md" || fail "the position error is not measured"
grep -qF '| `collisions` | steps |' "$md" || fail "collisions are not measured in the given world"
grep -q 'requested controls clipped' "$md" && fail "the report claims clipping the data cannot tell"
grep -q 'controls on a bound (the requests are not in the data)' "$md" || fail "the controls caption does not count the bounds"
# Compared with a run folder, each under its label.
expect_exit 0 "compare a run and a file" -- "$SAFETRACK" report "$work/p" "$work/nocmd.csv" \
  --label p --label mine --out "$work/mixed" -q
grep -qF '| metric | unit | p | mine |' "$work/mixed/report.md" || fail "a run and a file are not compared side by side"
# A folder holding only a trajectory.csv reports into itself.
mkdir "$work/logged"
cp "$work/ellipse.csv" "$work/logged/trajectory.csv"
expect_exit 0 "a folder with only a trajectory" -- "$SAFETRACK" report "$work/logged" -q
grep -qF '# Trajectory report: logged' "$work/logged/report.md" || fail "the folder is not reported under its name"
expect_refused "labels that do not match" "--label: 1 labels for 2 trajectories" \
  "$work/ellipse.csv" "$work/nocmd.csv" --label one --out "$work/never"

# Text from input files cannot inject markup: scenario names are refused,
# and folder names and metrics.json keys and values are escaped.
printf "name = '<script>alert(1)</script>|x'\n" >"$work/inject.toml"
expect_exit 2 "script in the scenario name" -- "$SAFETRACK" run --scenario "$work/inject.toml" --out "$work/never"
expect_stderr "inject.toml:1:8: name: expected"
evil='<img src=x onerror=alert(1)>|x'
inputs_of "$work/cec" "$work/$evil"
sed -i '2i\  "<script>alert(1)</script>|x": "<script>alert(2)</script>",' "$work/$evil/metrics.json"
expect_exit 0 "hostile names" -- "$SAFETRACK" report "$work/$evil" -q
html="$work/$evil/report.html"
grep -qi '<script\|<img src=x' "$html" && fail "report.html lets markup through"
grep -qF '&lt;script&gt;alert(1)&lt;/script&gt;|x' "$html" || fail "report.html lacks the escaped metric key"
grep -qF '&lt;img src=x onerror=alert(1)&gt;|x' "$html" || fail "report.html lacks the escaped folder name"
grep -qF '| `<script>alert(1)</script>\|x` |  | \<script\>alert(2)\</script\> |' "$work/$evil/report.md" ||
  fail "report.md does not escape the metric: $(grep alert "$work/$evil/report.md")"
grep -qF '**\<img src=x onerror=alert(1)\>\|x**' "$work/$evil/report.md" || fail "report.md does not escape the folder name"

finish report_cli_test
