#!/usr/bin/env bash
# A disk that fills up part way, end to end: under a file-size limit of
# 300 KB (RLIMIT_FSIZE with SIGXFSZ ignored, so a write fails with EFBIG as
# it would with ENOSPC) `safetrack run` exits 2 naming the file it could not
# write; every file it left is complete (equal to an unlimited run's), there
# is no temporary file, and a failed run into an existing run folder keeps
# that folder's old files intact and leaves it without a manifest, so that
# `safetrack verify` says the run did not finish. Needs SAFETRACK.
set -u
source "$(dirname "$0")/cli_lib.sh"

full_disk() {
  (trap '' XFSZ; exec prlimit --fsize=300000 "$@")
}

"$SAFETRACK" run --seed 4 --no-timing -q --out "$work/whole" ||
  fail "the unlimited run failed"

expect_exit 2 "a run on a full disk" -- full_disk "$SAFETRACK" run --seed 4 \
  --no-timing -q --out "$work/full"
expect_stderr "$work/full/animation.gif: cannot write: File too large"
for file in "$work/full"/* "$work/full"/figures/*; do
  [ -f "$file" ] || continue
  name=${file#"$work/full/"}
  cmp -s "$file" "$work/whole/$name" || fail "$name is not the complete file"
done
[ -e "$work/full/trajectory.csv" ] || fail "nothing was written before the GIF"
[ ! -e "$work/full/animation.gif" ] || fail "a partial animation.gif"
[ ! -e "$work/full/run.json" ] || fail "a manifest for a run that did not finish"
left=$(find "$work" -name '*.tmp.*' | head -3)
[ -z "$left" ] || fail "temporary files left: $left"

# Over an existing run of another seed: its old animation stays as it was.
cp -r "$work/whole" "$work/again"
expect_exit 2 "a second run on a full disk" -- full_disk "$SAFETRACK" run \
  --seed 5 --no-timing -q --out "$work/again"
cmp -s "$work/again/animation.gif" "$work/whole/animation.gif" ||
  fail "the old animation.gif was damaged"
expect_exit 2 "verify after a failed run" -- "$SAFETRACK" verify "$work/again"
expect_stderr "no run.json (the run did not finish"
left=$(find "$work" -name '*.tmp.*' | head -3)
[ -z "$left" ] || fail "temporary files left: $left"

finish full_disk_cli_test
