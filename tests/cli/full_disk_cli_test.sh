#!/usr/bin/env bash
# A disk that fills up part way, end to end: under a file-size limit of
# 300 KB (RLIMIT_FSIZE with SIGXFSZ ignored, so a write fails with EFBIG as
# it would with ENOSPC) `safetrack run` exits 2 naming the file it could not
# write and leaves no output: a run folder it was to create does not exist
# afterwards, and a run into an existing run folder leaves that folder's
# previous run whole (its files and its manifest: `safetrack verify` passes).
# No temporary file is left. Needs SAFETRACK.
set -u
source "$(dirname "$0")/cli_lib.sh"

full_disk() {
  (trap '' XFSZ; exec prlimit --fsize=300000 "$@")
}

"$SAFETRACK" run --seed 4 --no-timing -q --out "$work/whole" ||
  fail "the unlimited run failed"

expect_exit 2 "a run on a full disk" -- full_disk "$SAFETRACK" run --seed 4 \
  --no-timing -q --out "$work/full"
expect_stderr "animation.gif: cannot write: File too large"
[ ! -e "$work/full" ] || fail "a failed run left its folder: $(find "$work/full" | head -5)"
left=$(find "$work" -name '*.tmp.*' | head -3)
[ -z "$left" ] || fail "temporary files left: $left"

# Over an existing run of another seed: that run stays whole.
cp -r "$work/whole" "$work/again"
expect_exit 2 "a second run on a full disk" -- full_disk "$SAFETRACK" run \
  --seed 5 --no-timing -q --out "$work/again"
diff -r "$work/again" "$work/whole" >/dev/null ||
  fail "the previous run was changed: $(diff -rq "$work/again" "$work/whole" | head -3)"
expect_exit 0 "verify after a failed run" -- "$SAFETRACK" verify "$work/again"
expect_stdout "complete"
left=$(find "$work" -name '*.tmp.*' -o -name '.run-staging' | head -3)
[ -z "$left" ] || fail "temporary files left: $left"

finish full_disk_cli_test
