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

# A manifest that lies about its run: files of a P run, seed 4, under a
# run.json that says CEC, seed 9 (as two writers interleaving left one).
cp -r "$work/r" "$work/lie"
sed -i 's/"controller": "p"/"controller": "cec"/; s/"seed": 4/"seed": 9/' "$work/lie/run.json"
expect_exit 1 "verify a manifest that lies" -- "$SAFETRACK" verify "$work/lie"
expect_stdout "run.json says controller cec, scenario.toml p"
expect_stdout "run.json says seed 9, scenario.toml 4"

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

# A manifest cannot make a run remove files outside its folder: a run.json
# planted with a path through a link to another folder is not followed.
mkdir -p "$work/outside" "$work/planted"
echo keep >"$work/outside/victim.txt"
ln -s "$work/outside" "$work/planted/link"
sed 's|"path": "metrics.json"|"path": "link/victim.txt"|' "$work/r/run.json" \
  >"$work/planted/run.json"
grep -qF '"link/victim.txt"' "$work/planted/run.json" || fail "the planted manifest was not made"
expect_exit 0 "run into a folder with a planted manifest" -- \
  "$SAFETRACK" run "${run[@]}" --out "$work/planted"
[ -f "$work/outside/victim.txt" ] || fail "a planted manifest removed a file outside the folder"

# One writer per folder: while another safetrack holds the folder's lock
# (`flock` holds it here, with the holder line safetrack writes), run,
# report, render into it, sweep and snapshot update are refused with exit
# 2 naming the holder, and the folder is left as it was.
held="$work/r"
echo "4242 run" >"$held/.lock"
# -o: flock holds the lock itself, not the command it starts.
# Blocking: the probe below holds the lock for an instant, and a
# non-blocking holder that tried then would give up.
flock -o "$held/.lock" sleep 60 &
holder=$!
# Until flock holds it (up to 30 s: a loaded machine starts it late).
for _ in $(seq 300); do flock -n "$held/.lock" true 2>/dev/null || break; sleep 0.1; done
flock -n "$held/.lock" true 2>/dev/null && fail "flock never took the lock"
before=$(cd "$held" && find . -type f ! -name .lock | sort | xargs sha256sum)
printf 'name = "tiny"\nseeds = 1\n[[case]]\nname = "p"\nset = ["controller.kind=p", "time.duration=2.0"]\n' \
  >"$work/tiny.toml"
for command in "run ${run[*]} --out $held" "report $held" \
  "render $held/trajectory.csv -q" "sweep $work/tiny.toml --out $held -q" \
  "snapshot update $held $work/planted"; do
  # shellcheck disable=SC2086
  expect_exit 2 "$command while the folder is held" -- "$SAFETRACK" $command
  expect_stderr "safetrack run (PID 4242) is writing this folder"
done
after=$(cd "$held" && find . -type f ! -name .lock | sort | xargs sha256sum)
[ "$before" = "$after" ] || fail "a refused writer changed the folder"
sleeper=$(pgrep -P "$holder")
kill "$holder" $sleeper 2>/dev/null
wait "$holder" 2>/dev/null
expect_exit 0 "run once the folder is free" -- "$SAFETRACK" run "${run[@]}" --out "$held"
[ -e "$held/.lock" ] && fail "the run left its lock file"

finish manifest_cli_test
