#!/usr/bin/env bash
# Run folders and their run.json manifests end to end: a run writes the
# manifest last and lists every file it wrote; `verify` passes on a
# complete folder and names a truncated, changed or missing file; a new run
# into the same folder replaces that run's files only; `report` keeps the
# manifest true and refuses a folder whose files no longer match it.
set -u
source "$(dirname "$0")/cli_lib.sh"

run=(--controller p --steps 20 --no-timing --size 96x96 -q)
expect_exit 0 "run with frames" -- "$SAFETRACK" run "${run[@]}" --seed 4 --frames --out "$work/r"
[ -f "$work/r/run.json" ] || fail "no run.json"
listed=$(grep -c '"path"' "$work/r/run.json")
actual=$(cd "$work/r" && find . -type f ! -name run.json | wc -l)
[ "$listed" -eq "$actual" ] || fail "run.json lists $listed files, the folder holds $actual"
grep -qF '"path": "frames/frame_0020.png"' "$work/r/run.json" || fail "frames not listed"
grep -qF '"--frames"' "$work/r/run.json" || fail "the command is not recorded"
expect_exit 0 "verify a complete run" -- "$SAFETRACK" verify "$work/r"
expect_stdout "complete, $listed files match run.json"
(cd "$work/r" && sha256sum --quiet -c <(sed -n 's/.*"path": "\(.*\)",/\1/p; s/.*"sha256": "\(.*\)"/\1/p' run.json | paste - - | awk '{print $2 "  " $1}')) ||
  fail "sha256sum disagrees with run.json"

cp -r "$work/r" "$work/cut"
truncate -s 50 "$work/cut/trajectory.csv"
echo x >>"$work/cut/metrics.json"
rm "$work/cut/frames/frame_0003.png"
expect_exit 1 "verify a damaged run" -- "$SAFETRACK" verify "$work/cut"
expect_stdout "trajectory.csv: 50 bytes, the manifest says"
expect_stdout "frames/frame_0003.png: missing"
expect_stdout "3 file(s) differ"
expect_exit 2 "report refuses a damaged run" -- "$SAFETRACK" report "$work/cut"
expect_stderr "run.json no longer matches the run"
rm "$work/cut/run.json"
expect_exit 2 "verify without a manifest" -- "$SAFETRACK" verify "$work/cut"
expect_stderr "no run.json (the run did not finish"

# A second run into the folder: its frames are gone (the new run wrote
# none), the user's own file stays, the manifest is new and complete.
echo "my notes" >"$work/r/notes.txt"
expect_exit 0 "second run" -- "$SAFETRACK" run "${run[@]}" --seed 5 --out "$work/r"
[ -d "$work/r/frames" ] && fail "the previous run's frames were left behind"
[ -f "$work/r/notes.txt" ] || fail "a file that was not the run's was removed"
grep -qF "notes.txt" "$work/r/run.json" && fail "the user's file was listed"
expect_exit 0 "verify the second run" -- "$SAFETRACK" verify "$work/r"

# report rewrites its files and the manifest with them.
expect_exit 0 "report at another dpi" -- "$SAFETRACK" report "$work/r" --dpi 60 -q
expect_exit 0 "verify after report" -- "$SAFETRACK" verify "$work/r"

finish manifest_cli_test
