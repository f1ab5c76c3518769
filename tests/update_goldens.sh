#!/usr/bin/env bash
# Regenerates safetrack's goldens on purpose, after a change that is meant
# to change what they show; tests only ever read them.
#   tests/update_goldens.sh [path/to/safetrack]     (default: build/safetrack)
# - the snapshot goldens (tests/golden/snapshots/) from fresh runs, each
#   folder replaced in one step, its snapshot.toml kept;
# - the golden frames (tests/golden/*.png) from the images the renderer
#   tests draw (they are run with SAFETRACK_GOLDEN_OUT, which makes each
#   write the image it compared; a test whose golden differs fails, as it
#   should, and its image is taken).
# Prints each golden file that changed; review `git diff --stat tests/golden`
# and commit the goldens with the change that explains them.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
safetrack=${1:-$here/../build/safetrack}
tests_dir=$(dirname "$safetrack")/tests
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

before=$work/before
mkdir -p "$before"
cp -r "$here/golden/." "$before/"

bash "$here/snapshot_runs.sh" "$safetrack" "$work/runs"
for name in p cec gpi cec-240; do
  "$safetrack" snapshot update "$here/golden/snapshots/$name" \
    "$work/runs/$name" >/dev/null
done

frames=$work/frames
mkdir -p "$frames"
SAFETRACK_GOLDEN_OUT=$frames "$tests_dir/cairo_renderer_test" \
  --gtest_filter='CairoRendererTest.FrameMatchesTheGoldenImage' >/dev/null ||
  true
if [ -x "$tests_dir/gl_renderer_test" ]; then
  SAFETRACK_GOLDEN_OUT=$frames "$tests_dir/gl_renderer_test" \
    --gtest_filter='Backends/GlTest.GoldenView/OSMesa:Backends/GlTest.SurfacePeakIsDrawnWhereTheMaximumIs/OSMesa' \
    >/dev/null || true
fi
for frame in "$frames"/*.png; do
  [ -e "$frame" ] || { echo "update_goldens.sh: no frames were drawn" >&2; exit 1; }
  cp "$frame" "$here/golden/$(basename "$frame")"
done

changed=0
while IFS= read -r file; do
  relative=${file#"$here/golden/"}
  if ! cmp -s "$file" "$before/$relative"; then
    echo "changed: tests/golden/$relative"
    changed=$((changed + 1))
  fi
done < <(find "$here/golden" -type f | sort)
echo "update_goldens.sh: $changed golden file(s) changed"
