#!/usr/bin/env bash
# Regenerates safetrack's snapshot goldens (tests/golden/snapshots/) from
# fresh runs, on purpose, after a change that is meant to change behaviour:
#   tests/update_goldens.sh [path/to/safetrack]     (default: build/safetrack)
# then review `git diff --stat tests/golden` and commit the goldens with the
# change that explains them. Each folder is replaced in one step and keeps
# its snapshot.toml.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
safetrack=${1:-$here/../build/safetrack}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bash "$here/snapshot_runs.sh" "$safetrack" "$work"
for name in p cec gpi; do
  "$safetrack" snapshot update "$here/golden/snapshots/$name" "$work/$name"
done
