#!/usr/bin/env bash
# Produces the short, fixed-seed, timing-free runs that safetrack's own
# snapshot goldens (tests/golden/snapshots/) hold:
#   p/    P controller, 40 steps: trajectory, metrics, a 160x160 GIF of every
#         4th step and the 240x240 frame of step 20
#   cec/  CEC controller, 40 steps: trajectory, metrics and the report's
#         trajectory figure at 50 dpi
#   gpi/  GPI controller on a 15 x 15 x 12 grid (solved in well under a
#         second), 40 steps: trajectory and metrics
#   cec-240/  the default scenario's whole CEC run, 240 steps: trajectory,
#         plans (the replay's warm starts), metrics and its scenario, checked
#         by `snapshot replay` (a whole-run
#         check of 240 CEC steps would fail on another compiler)
# Usage: snapshot_runs.sh SAFETRACK OUT_FOLDER
set -euo pipefail
safetrack=$1
out=$2
mkdir -p "$out"
common=(--steps 40 --seed 10 --no-timing --no-report -q)
gpi_grid=(--set 'gpi.error_points=[15,15]' --set gpi.heading_points=12
          --set gpi.lookahead_v_points=7 --set gpi.lookahead_w_points=11)

"$safetrack" run --controller p "${common[@]}" --size 160x160 --stride 4 \
  --out "$out/p"
"$safetrack" render "$out/p/trajectory.csv" --step 20 --size 240x240 \
  --out "$out/p/frame_0020.png" -q

"$safetrack" run --controller cec "${common[@]}" --no-gif \
  --out "$out/cec"
"$safetrack" report "$out/cec" --dpi 50 -q
find "$out/cec/figures" -type f ! -name trajectory.png -delete
rm -f "$out/cec/plan.csv" "$out/cec/report.md" "$out/cec/report.html"

"$safetrack" gpi "${gpi_grid[@]}" --out "$out/gpi.policy" -q
"$safetrack" run --controller gpi "${common[@]}" --no-gif "${gpi_grid[@]}" \
  --policy "$out/gpi.policy" --out "$out/gpi"
rm -f "$out/gpi.policy"
# Its scenario names that temporary policy file: not kept with the golden.
rm -f "$out/gpi/scenario.toml"

"$safetrack" run --controller cec --seed 10 --no-timing --no-report -q \
  --no-gif --out "$out/cec-240"
# The manifests list files the goldens leave out.
rm -f "$out"/{p,cec,gpi,cec-240}/run.json
