# Headless Chromium for the page tests; source it after cli_lib.sh.
#   need_chromium NAME   sets $chromium (CHROMIUM may name the browser), or
#                        skips NAME (fails it under SAFETRACK_REQUIRE_ALL);
#   browse ARGS...       runs it on ARGS, its log in $work/chromium.log.
need_chromium() {
  chromium=${CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
  [ -n "$chromium" ] || skip_or_fail "$1" \
    "chromium not found (Debian package chromium; ./dev.sh installs it)"
}

# Root in CI needs --no-sandbox; a private profile and no /dev/shm keep runs
# independent of the machine. Virtual time ends the page's wait as soon as
# it is idle, up to the budget.
browse() {
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu \
    --disable-dev-shm-usage --no-first-run --disable-extensions \
    --hide-scrollbars --mute-audio --user-data-dir="$work/profile" \
    --allow-file-access-from-files --virtual-time-budget=10000 "$@" \
    2>"$work/chromium.log"
}
