#!/usr/bin/env bash
# Compares safetrack's GIF of the default run with what ffmpeg's
# palettegen/paletteuse followed by gifsicle -O3 make of the same frames,
# at 800x800 and 600x600, and with the course starter's content (no heads-up
# text, no plan). Needs ffmpeg and gifsicle (comparison tools only; never
# runtime dependencies): apt-get install ffmpeg gifsicle
#   bench/gif_compare.sh [build-folder]
set -euo pipefail
build=${1:-build}
safetrack="$build/safetrack"
for tool in ffmpeg gifsicle; do
  command -v "$tool" >/dev/null || { echo "needs $tool" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$safetrack" run -q --no-gif --no-timing --out "$work/run"
size() { stat -c %s "$1"; }

compare() {
  local label=$1
  shift
  local dir="$work/$label"
  mkdir -p "$dir"
  local start end
  start=$(date +%s.%N)
  "$safetrack" render "$work/run/trajectory.csv" -q --out "$dir/safetrack.gif" "$@"
  end=$(date +%s.%N)
  local ours_s
  ours_s=$(echo "$end - $start" | bc)
  "$safetrack" render "$work/run/trajectory.csv" -q --out "$dir/frames" "$@"
  ffmpeg -loglevel error -y -framerate 15 -i "$dir/frames/frame_%04d.png" \
    -vf "split[a][b];[a]palettegen[p];[b][p]paletteuse" "$dir/ff.gif"
  gifsicle -O3 "$dir/ff.gif" -o "$dir/ff-O3.gif"
  ffmpeg -loglevel error -y -framerate 15 -i "$dir/frames/frame_%04d.png" \
    -vf "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=none:diff_mode=rectangle" \
    "$dir/ff-nodither.gif"
  gifsicle -O3 "$dir/ff-nodither.gif" -o "$dir/ff-nodither-O3.gif"
  printf '%-28s safetrack %7d B (%.2f s)   ffmpeg+gifsicle -O3 %7d B   no-dither+diff %7d B\n' \
    "$label" "$(size "$dir/safetrack.gif")" "$ours_s" "$(size "$dir/ff-O3.gif")" \
    "$(size "$dir/ff-nodither-O3.gif")"
}

compare default-800 --size 800x800
compare default-600 --size 600x600
compare starter-content-600 --size 600x600 --set render.show_hud=false \
  --set render.show_plan=false --set render.show_grid=false
