# Shared helpers of the end-to-end shell tests; source it after `set -u`.
# Gives a temporary folder $work (removed on exit), a failure count, and:
#   expect_exit CODE DESCRIPTION -- COMMAND...  runs COMMAND, keeping its
#       output in $work/stdout and $work/stderr, and checks its exit code;
#   expect_stdout TEXT / expect_stderr TEXT     checks that output holds TEXT;
#   fail MESSAGE                                counts a failure;
#   skip_or_fail NAME REASON                    exits 77 (ctest: skipped),
#       or 1 under SAFETRACK_REQUIRE_ALL (CI), where nothing may be missing;
#   finish NAME                                 reports and exits 0 or 1.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

skip_or_fail() {
  if [ -n "${SAFETRACK_REQUIRE_ALL:-}" ] && [ "$SAFETRACK_REQUIRE_ALL" != 0 ]; then
    echo "FAIL: $1: $2 (a failure: SAFETRACK_REQUIRE_ALL is set)"
    exit 1
  fi
  echo "$1: skipped: $2"
  exit 77
}

expect_exit() {
  local code=$1 what=$2
  shift 3
  "$@" >"$work/stdout" 2>"$work/stderr"
  local actual=$?
  [ "$actual" -eq "$code" ] ||
    fail "$what: exit $actual, expected $code ($(head -c 600 "$work/stdout" "$work/stderr"))"
}

expect_stdout() {
  grep -qF -- "$1" "$work/stdout" || fail "stdout lacks '$1': $(cat "$work/stdout")"
}

expect_stderr() {
  grep -qF -- "$1" "$work/stderr" || fail "stderr lacks '$1': $(cat "$work/stderr")"
}

finish() {
  if [ "$failures" -gt 0 ]; then
    echo "$1: $failures check(s) failed"
    exit 1
  fi
  echo "$1: all checks passed"
  exit 0
}
