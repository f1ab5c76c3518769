#!/usr/bin/env bash
# End-to-end checks of the safetrack command line: exit codes, messages and
# the files a run writes. Needs SAFETRACK (the binary) in the environment.
set -u
. "$(dirname "$0")/cli_lib.sh"

expect_exit 0 "--help" -- "$SAFETRACK" --help
grep -q "run" "$work/stdout" || fail "--help does not list run"
expect_exit 0 "run --help" -- "$SAFETRACK" run --help
for flag in --scenario --controller --seed --noise --steps --out --set --no-timing; do
  grep -qF -- "$flag" "$work/stdout" || fail "run --help does not list $flag"
done
expect_exit 0 "--version" -- "$SAFETRACK" --version
grep -qE "^safetrack [0-9]+\.[0-9]+\.[0-9]+" "$work/stdout" || fail "--version prints $(cat "$work/stdout")"

expect_exit 2 "no subcommand" -- "$SAFETRACK"
expect_exit 2 "unknown flag" -- "$SAFETRACK" run --bogus
expect_stderr "safetrack: error:"
expect_exit 2 "bad seed" -- "$SAFETRACK" run --seed -3 --out "$work/x"

# A default run writes the three files and prints the metrics table.
expect_exit 0 "default run" -- "$SAFETRACK" run --out "$work/run"
for file in trajectory.csv metrics.json scenario.toml; do
  [ -s "$work/run/$file" ] || fail "default run did not write $file"
done
[ "$(wc -l <"$work/run/trajectory.csv")" -eq 242 ] || fail "trajectory.csv should have a header and 241 rows"
grep -q "starter_error" "$work/stdout" || fail "metrics table not printed"
ls -A "$work/run" | grep -q '\.tmp\.' && fail "temporary files left behind"

# The same inputs give the same bytes; the resolved scenario reproduces the run.
expect_exit 0 "run a" -- "$SAFETRACK" run --no-timing --seed 4 --out "$work/a"
expect_exit 0 "run b" -- "$SAFETRACK" run --no-timing --seed 4 --out "$work/b" -q
[ -s "$work/stdout" ] && fail "--quiet printed something"
for file in trajectory.csv metrics.json scenario.toml; do
  cmp -s "$work/a/$file" "$work/b/$file" || fail "$file differs between identical runs"
done
expect_exit 0 "rerun resolved" -- "$SAFETRACK" run --no-timing --scenario "$work/a/scenario.toml" --out "$work/c"
cmp -s "$work/a/trajectory.csv" "$work/c/trajectory.csv" || fail "resolved scenario.toml does not reproduce the run"
expect_exit 0 "other seed" -- "$SAFETRACK" run --no-timing --seed 5 --out "$work/d"
cmp -s "$work/a/trajectory.csv" "$work/d/trajectory.csv" && fail "another seed gave the same trajectory"

# Shorthands and overrides reach the scenario.
expect_exit 0 "overrides" -- "$SAFETRACK" run --steps 7 --noise off --set robot.start=[2,0,0] --out "$work/e"
[ "$(wc -l <"$work/e/trajectory.csv")" -eq 9 ] || fail "--steps 7 should give 8 rows"
grep -q '^stream = "off"' "$work/e/scenario.toml" || fail "--noise off not in the resolved scenario"
grep -q '^start = \[2.0, 0.0, 0.0\]' "$work/e/scenario.toml" || fail "--set robot.start not applied"
sed -n 2p "$work/e/trajectory.csv" | grep -q '^0,0,2,0,0,' || fail "start pose not used"

# Bad input: one clear message, exit code 2, nothing written.
printf '[noise]\nsigma = [0.04, -0.04, 0.004]\n' >"$work/bad.toml"
expect_exit 2 "negative sigma" -- "$SAFETRACK" run --scenario "$work/bad.toml" --out "$work/never"
expect_stderr "bad.toml:2:9: noise.sigma: expected standard deviations >= 0, found -0.04"
[ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "error message is not one line: $(cat "$work/stderr")"
[ -e "$work/never" ] && fail "a failed run created its output folder"
expect_exit 2 "missing file" -- "$SAFETRACK" run --scenario "$work/nope.toml" --out "$work/never"
expect_stderr "nope.toml: cannot open for reading"
expect_exit 2 "bad --set" -- "$SAFETRACK" run --set time.dt=-1 --out "$work/never"
expect_stderr "time.dt: expected a positive number"
expect_exit 2 "unknown controller" -- "$SAFETRACK" run --controller bogus --out "$work/never"
expect_stderr "controller.kind: expected one of"
touch "$work/file"
expect_exit 2 "output folder is a file" -- "$SAFETRACK" run --out "$work/file"
expect_stderr "cannot create folder"

# The numpy-legacy stream reproduces the course starter's accumulated error.
expect_exit 0 "numpy-legacy" -- "$SAFETRACK" run --controller p --noise numpy-legacy --seed 10 --no-gif --out "$work/np"
grep -q '"starter_error": 2180.50336956363' "$work/np/metrics.json" || fail "numpy-legacy run differs from the starter: $(grep starter_error "$work/np/metrics.json")"

# Rendering: the GIF of a run, a single frame, PNG frames, and bad input.
expect_exit 0 "run writes a GIF" -- "$SAFETRACK" run --controller p --steps 20 --size 120x100 --out "$work/g"
head -c 6 "$work/g/animation.gif" | grep -q "GIF89a" || fail "animation.gif is not a GIF"
expect_exit 0 "run --no-gif --frames" -- "$SAFETRACK" run --controller p --steps 5 --no-gif --frames --size 64x64 --out "$work/h"
[ -e "$work/h/animation.gif" ] && fail "--no-gif wrote a GIF"
[ "$(ls "$work/h/frames" | wc -l)" -eq 6 ] || fail "--frames should write 6 PNG frames"
expect_exit 0 "render a step" -- "$SAFETRACK" render "$work/g/trajectory.csv" --step 3 --out "$work/one.png"
head -c 8 "$work/one.png" | grep -q "PNG" || fail "render --step did not write a PNG"
expect_exit 0 "render beside the CSV" -- "$SAFETRACK" render "$work/g/trajectory.csv" --fps 10 -q
printf 'step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w
0,0,1.5,0,1.57,2,0,1.57,0.3,0
1,0.5,1.6,0.1,1.6,1.9,0.4,1.6,,
' >"$work/other.csv"
expect_exit 0 "render another tool's CSV" -- "$SAFETRACK" render "$work/other.csv" --out "$work/other.gif" -q
[ -s "$work/other.gif" ] || fail "other tool's CSV not rendered"
expect_exit 2 "render a missing CSV" -- "$SAFETRACK" render "$work/none.csv" --out "$work/never.gif"
expect_stderr "none.csv: cannot open for reading"
printf 'step,t,x,theta
0,0,1,2
' >"$work/short.csv"
expect_exit 2 "render a CSV without the columns" -- "$SAFETRACK" render "$work/short.csv" --out "$work/never.gif"
expect_stderr "short.csv:1: no column 'y' (a trajectory needs at least x and y; found 4 columns)"
printf 'step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w
0,0,1.5,zero,1.57,2,0,1.57,0.3,0
' >"$work/cell.csv"
expect_exit 2 "render a non-numeric cell" -- "$SAFETRACK" render "$work/cell.csv" --out "$work/never.gif"
expect_stderr "cell.csv:2: column 4 ('y'): expected a number, found 'zero'"
printf 'step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w
' >"$work/empty.csv"
expect_exit 2 "render an empty trajectory" -- "$SAFETRACK" render "$work/empty.csv" --out "$work/never.gif"
expect_stderr "no rows"
expect_exit 2 "render a step out of range" -- "$SAFETRACK" render "$work/g/trajectory.csv" --step 99 --out "$work/never.png"
expect_stderr "--step: expected a frame from 0 to 20"
expect_exit 2 "render into a folder that is a file" -- "$SAFETRACK" render "$work/g/trajectory.csv" --out "$work/file/x.gif"
[ -e "$work/never.gif" ] || [ -e "$work/never.png" ] && fail "a failed render left an output file"
ls -A "$work" | grep -q '\.tmp\.' && fail "a failed render left a temporary file"
expect_exit 2 "bad --size" -- "$SAFETRACK" render "$work/g/trajectory.csv" --size 0x9 --out "$work/never.gif"
expect_stderr "--size: expected WxH"

# Trajectories from elsewhere: columns by name, other formats, a world of
# their own or none (never the default course's), a run folder by name.
mkdir -p "$work/foreign"
{
  echo "speed,time,y,x"
  for k in $(seq 0 59); do
    echo "1.0,$k,$(echo "5 + 3 * s($k / 9.55)" | bc -l),$(echo "10 + 8 * c($k / 9.55)" | bc -l)"
  done
} >"$work/foreign/ellipse.csv"
for k in $(seq 0 19); do
  echo "{\"x\": $k, \"y\": $((k / 2)), \"yaw\": 26.565}"
done >"$work/foreign/log.jsonl"
{
  echo "# timestamp tx ty tz qx qy qz qw"
  for k in $(seq 0 19); do echo "$((100 + k)).5 $k $((k % 3)) 0 0 0 0 1"; done
} >"$work/foreign/run.tum"
printf '[[obstacle]]\ncenter = [10.0, 5.0]\nradius = 1.0\n' >"$work/foreign/world.toml"
expect_exit 0 "render a foreign CSV in no world" -- "$SAFETRACK" render "$work/foreign/ellipse.csv" \
  --step 30 --out "$work/foreign/none.png" -q
expect_exit 0 "render it in a world of its own" -- "$SAFETRACK" render "$work/foreign/ellipse.csv" \
  --world "$work/foreign/world.toml" --step 30 --out "$work/foreign/world.png" -q
cmp -s "$work/foreign/none.png" "$work/foreign/world.png" && fail "--world drew nothing more"
expect_exit 0 "render JSON Lines in degrees" -- "$SAFETRACK" render "$work/foreign/log.jsonl" \
  --degrees --dt 0.1 --out "$work/foreign/log.gif" -q
expect_exit 0 "render a TUM file" -- "$SAFETRACK" render "$work/foreign/run.tum" \
  --out "$work/foreign/tum.gif" -q
cp "$work/foreign/run.tum" "$work/foreign/run.poses"
expect_exit 0 "--format tum for another extension" -- "$SAFETRACK" render "$work/foreign/run.poses" \
  --format tum --out "$work/foreign/tum2.gif" -q
cmp -s "$work/foreign/tum.gif" "$work/foreign/tum2.gif" || fail "--format tum read another trajectory"
expect_exit 0 "render a run folder by its name" -- "$SAFETRACK" render "$work/g" \
  --step 2 --out "$work/foreign/folder.png" -q
expect_exit 2 "--world and --scenario together" -- "$SAFETRACK" render "$work/foreign/ellipse.csv" \
  --world "$work/foreign/world.toml" --scenario "$work/g/scenario.toml" --out "$work/foreign/never.gif"
expect_stderr "--world and --scenario both give the world"
printf '[robot]\nstart = [0, 0, 0]\n' >"$work/foreign/bad_world.toml"
expect_exit 2 "a world file with more than a world" -- "$SAFETRACK" render "$work/foreign/ellipse.csv" \
  --world "$work/foreign/bad_world.toml" --out "$work/foreign/never.gif"
expect_stderr "bad_world.toml:1:2: robot: unknown key"
[ ! -e "$work/foreign/never.gif" ] || fail "a refused render wrote its output"
# Several runs in one animation: a run folder, a foreign log; labels.
expect_exit 0 "two runs in one animation" -- "$SAFETRACK" render "$work/g" \
  "$work/foreign/log.jsonl" --label safetrack --label mine --out "$work/foreign/two.gif" -q
expect_exit 2 "labels that do not match the runs" -- "$SAFETRACK" render "$work/g" \
  "$work/foreign/log.jsonl" --label one --out "$work/foreign/never.gif"
expect_stderr "--label: 1 labels for 2 trajectories; give one for each, or none"
expect_exit 2 "more runs than colours" -- "$SAFETRACK" render $(for i in 1 2 3 4 5 6 7 8; do echo "$work/g"; done) \
  --out "$work/foreign/never.gif"
expect_stderr "at most 7 trajectories in one animation, given 8"
[ ! -e "$work/foreign/never.gif" ] || fail "a refused render wrote its output"

# A CSV reference beside its scenario, the documented way, run from the
# folder that holds both: the run folder keeps its own reference.csv, so it
# runs again, renders and reports wherever it is; --set keys in any order.
mkdir -p "$work/mine"
(echo "x,y,theta"; cut -d, -f6,7,8 "$work/e/trajectory.csv" | tail -n +2) >"$work/mine/myref.csv"
printf '[reference]\nkind = "csv"\npath = "myref.csv"\n' >"$work/mine/my_experiment.toml"
(cd "$work/mine" && "$SAFETRACK" run --scenario my_experiment.toml --controller p \
  --no-timing -q --out out/mine) >"$work/stdout" 2>"$work/stderr" ||
  fail "a run with a CSV reference beside its scenario: $(cat "$work/stderr")"
[ -f "$work/mine/out/mine/run.json" ] || fail "the CSV-reference run did not finish"
grep -qF "path = 'reference.csv'" "$work/mine/out/mine/scenario.toml" ||
  fail "the run folder's scenario does not name its own reference.csv"
mv "$work/mine/out/mine" "$work/moved"
expect_exit 0 "run again from the moved folder's scenario" -- "$SAFETRACK" run \
  --scenario "$work/moved/scenario.toml" --no-timing -q --out "$work/again"
cmp -s "$work/moved/trajectory.csv" "$work/again/trajectory.csv" ||
  fail "the moved folder's scenario does not reproduce its run"
expect_exit 0 "report the moved folder" -- "$SAFETRACK" report "$work/moved" -q
expect_exit 0 "verify the moved folder" -- "$SAFETRACK" verify "$work/moved"
expect_exit 0 "--set reference.path before reference.kind" -- "$SAFETRACK" run \
  --set "reference.path=$work/mine/myref.csv" --set reference.kind=csv \
  --controller p --no-timing -q --no-report --no-gif --out "$work/set"
cmp -s "$work/set/reference.csv" "$work/moved/reference.csv" ||
  fail "--set in another order read another reference"

# Polygon obstacles: drawn and measured; the P controller runs among them
# (its safety filter is off), the controllers that keep clear of obstacles
# refuse them and say why.
cat >"$work/poly.toml" <<'TOML'
[[obstacle]]
polygon = [[-2.5, -2.5], [-1.5, -2.5], [-1.5, -1.5], [-2, -1.5], [-2, -2], [-2.5, -2]]
TOML
expect_exit 2 "cec among polygons" -- "$SAFETRACK" run --scenario "$work/poly.toml" --out "$work/polycec" -q
expect_stderr "obstacle: the cec controller (and the gpi controller, which falls back on it) keeps clear of circles only"
[ ! -e "$work/polycec" ] || fail "a refused run left its folder"
expect_exit 2 "p with the safety filter among polygons" -- "$SAFETRACK" run --scenario "$work/poly.toml" \
  --controller p --set safety.mode=on --out "$work/polyon" -q
expect_stderr "the safety filter keeps clear of circles only"
expect_exit 0 "p among polygons" -- "$SAFETRACK" run --scenario "$work/poly.toml" --controller p \
  --no-timing --steps 60 --size 200x200 -q --out "$work/polyp"
grep -qF 'polygon = [[-2.5, -2.5], [-1.5, -2.5]' "$work/polyp/scenario.toml" ||
  fail "the resolved scenario lost the polygon: $(grep -A1 obstacle "$work/polyp/scenario.toml")"
expect_exit 0 "the polygon's run again" -- "$SAFETRACK" run --scenario "$work/polyp/scenario.toml" \
  --no-timing --size 200x200 -q --out "$work/polyp2"
cmp -s "$work/polyp/metrics.json" "$work/polyp2/metrics.json" || fail "the resolved polygon scenario does not reproduce its run"
grep -qF 'polygon (-2.5, -2.5) (-1.5, -2.5)' "$work/polyp/report.md" || fail "the report does not list the polygon"
# A position inside the polygon is a collision, at the distance to its
# nearest edge: render a two-row trajectory there in the polygon's world.
printf 'x,y\n-2.25,-2.4\n-2.25,-2.3\n' >"$work/inside.csv"
expect_exit 0 "report inside a polygon" -- "$SAFETRACK" report "$work/inside.csv" \
  --world "$work/poly.toml" --out "$work/inside" -q
grep -qF '| `collisions` | steps | 2 |' "$work/inside/report.md" || fail "the rows inside the polygon are not collisions"
grep -qF '| `min_clearance` | m | -0.2000 |' "$work/inside/report.md" ||
  fail "the clearance inside the polygon is not the distance to its edge: $(grep clearance "$work/inside/report.md")"
printf '[[obstacle]]\npolygon = [[0, 0], [1, 1], [1, 0], [0, 1]]\n' >"$work/bowtie.toml"
expect_exit 2 "a polygon that is not simple" -- "$SAFETRACK" render "$work/inside.csv" --world "$work/bowtie.toml" \
  --out "$work/never.gif"
expect_stderr "bowtie.toml:2:11: obstacle[1].polygon: edges 1 and 3 cross (a polygon must be simple)"

expect_exit 2 "the 3D view of a trajectory in no world" -- "$SAFETRACK" render "$work/foreign/ellipse.csv" \
  --view 3d --out "$work/never.gif"
expect_stderr "render.view: the 3D view frames an arena, and this trajectory is in no world"

# A grid: a panel per run on the same axes, its frames on one clock that a
# longer run extends past the first one's end.
expect_exit 0 "a grid of three runs" -- "$SAFETRACK" render "$work/e" "$work/polyp" "$work/foreign/ellipse.csv" \
  --layout grid --size 300x300 --out "$work/grid.gif" -q
head -c 6 "$work/grid.gif" | grep -q GIF89a || fail "--layout grid wrote no GIF"
expect_exit 0 "a grid frame past the first run's end" -- "$SAFETRACK" render "$work/e" "$work/polyp" \
  --layout grid --size 300x300 --step 40 --out "$work/grid40.png" -q
expect_exit 0 "the overlay of the same frame" -- "$SAFETRACK" render "$work/e" "$work/polyp" \
  --size 300x300 --step 40 --out "$work/overlay40.png" -q
cmp -s "$work/grid40.png" "$work/overlay40.png" && fail "--layout grid drew the overlay"
expect_exit 2 "an unknown layout" -- "$SAFETRACK" render "$work/e" "$work/polyp" --layout mosaic --out "$work/never.gif"
expect_stderr "--layout: mosaic not in {overlay,grid}"

finish cli_test
