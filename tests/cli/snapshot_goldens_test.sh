#!/usr/bin/env bash
# safetrack's own snapshot test: fresh short runs of the P, CEC and GPI
# controllers (and a frame and a GIF) against the committed goldens in
# tests/golden/snapshots/, and the whole 240-step CEC run of cec-240/
# replayed step by step (`snapshot replay`). On a difference the report names the file, step
# and column, and the diff figures are kept in $SNAPSHOT_DIFF_DIR (default: a
# temporary folder, printed). Regenerate on purpose with
# tests/update_goldens.sh. Needs SAFETRACK and SOURCE_DIR in the environment.
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bash "$SOURCE_DIR/tests/snapshot_runs.sh" "$SAFETRACK" "$work/runs" || {
  echo "FAIL: could not produce the runs"
  exit 1
}
diff_root=${SNAPSHOT_DIFF_DIR:-$(mktemp -d)}
failures=0
for name in p cec gpi; do
  "$SAFETRACK" snapshot check "$SOURCE_DIR/tests/golden/snapshots/$name" \
    "$work/runs/$name" --diff-dir "$diff_root/$name" \
    --junit "$work/$name.xml"
  code=$?
  if [ "$code" -ne 0 ]; then
    echo "FAIL: snapshot $name (exit $code); diff figures in $diff_root/$name"
    failures=$((failures + 1))
  fi
done
"$SAFETRACK" snapshot replay "$SOURCE_DIR/tests/golden/snapshots/cec-240" || {
  echo "FAIL: the 240-step CEC golden does not replay"
  failures=$((failures + 1))
}
[ "$failures" -eq 0 ] && [ -z "${SNAPSHOT_DIFF_DIR:-}" ] && rm -rf "$diff_root"
[ "$failures" -eq 0 ] || {
  echo "(tests/update_goldens.sh regenerates the goldens when the change is intended)"
  exit 1
}
echo "snapshot goldens: all match"
