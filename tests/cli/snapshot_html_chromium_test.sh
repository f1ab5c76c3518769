#!/usr/bin/env bash
# The review page of `snapshot check --html` in a real browser (headless
# Chromium): a mismatch of two runs (another seed: every file differs) and a
# match load with every image decoded, no script and no outside request; the
# failing files come first; the toggle of an image works without a script
# (golden, new, diff, side by side: exactly the chosen pane shows); and the
# JUnit file links the page. A harness page loads each review page in an
# iframe, clicks the toggle's labels and writes what it measured into its
# own DOM, which --dump-dom prints. Exits 77 (skipped) only when Chromium is
# absent, and fails then under SAFETRACK_REQUIRE_ALL (CI).
# Needs SAFETRACK (the binary); CHROMIUM may name the browser.
set -u
. "$(dirname "$0")/cli_lib.sh"
. "$(dirname "$0")/chromium_lib.sh"
need_chromium snapshot_html_chromium_test

expect_exit 0 "golden run" -- "$SAFETRACK" run --no-timing --steps 40 --seed 4 --size 240x240 --out "$work/golden" -q
expect_exit 0 "same run" -- "$SAFETRACK" run --no-timing --steps 40 --seed 4 --size 240x240 --out "$work/same" -q
expect_exit 0 "other seed" -- "$SAFETRACK" run --no-timing --steps 40 --seed 5 --size 240x240 --out "$work/other" -q
expect_exit 1 "check with a review page" -- "$SAFETRACK" snapshot check "$work/golden" "$work/other" \
  --no-diff --html "$work/differ" --junit "$work/differ.xml"
[ -f "$work/differ/index.html" ] || fail "no review page"
[ ! -e "$work/other.snapshot-diff" ] || fail "--no-diff wrote diff figures"
grep -qF "review page: $work/differ/index.html#file-" "$work/differ.xml" ||
  fail "the JUnit file does not link the review page: $(head -c 400 "$work/differ.xml")"
grep -qF "[[ATTACHMENT|$work/differ/index.html]]" "$work/differ.xml" ||
  fail "the JUnit file does not attach the review page"
expect_exit 0 "a match with a review page" -- "$SAFETRACK" snapshot check "$work/golden" "$work/same" \
  --html "$work/match" -q
[ -f "$work/match/index.html" ] || fail "no review page for a match"

# Per page: images, those not decoded, scripts, resources fetched, the
# verdict class of the first file section and of the last, sections; then
# for the first viewer, each label clicked in turn and the panes then shown.
cat >"$work/harness.html" <<'EOF'
<!DOCTYPE html>
<html><body>
<pre id="result"></pre>
<iframe id="differ" src="differ/index.html" style="width:1280px;height:900px"></iframe>
<iframe id="match" src="match/index.html" style="width:1280px;height:900px"></iframe>
<script>
function shown(doc, viewer) {
  return Array.from(viewer.querySelectorAll('.panes figure'))
      .filter(f => doc.defaultView.getComputedStyle(f).display !== 'none')
      .map(f => f.className).join('+') || 'none';
}
function check(name) {
  const frame = document.getElementById(name);
  let line;
  try {
    const doc = frame.contentDocument;
    const images = Array.from(doc.images);
    const broken = images.filter(i => !(i.complete && i.naturalWidth > 0));
    const sections = Array.from(doc.querySelectorAll('section.file'));
    line = name + ' images=' + images.length + ' broken=' + broken.length +
        ' scripts=' + doc.scripts.length +
        ' fetched=' + frame.contentWindow.performance
                           .getEntriesByType('resource').length +
        ' sections=' + sections.length +
        ' first=' + (sections.length ? sections[0].className : '') +
        ' last=' + (sections.length ? sections[sections.length - 1].className : '') +
        ' overflow=' + (doc.documentElement.scrollWidth > 1280);
    const viewer = doc.querySelector('.viewer');
    if (viewer) {
      line += ' initial=' + shown(doc, viewer);
      for (const label of viewer.querySelectorAll('label')) {
        label.click();
        line += ' ' + label.textContent.replace(/ /g, '_') + '=' + shown(doc, viewer);
      }
    }
  } catch (error) {
    line = name + ' error=' + error;
  }
  document.getElementById('result').textContent += 'RESULT ' + line + ' end\n';
}
for (const name of ['differ', 'match']) {
  document.getElementById(name).addEventListener('load', () => check(name));
}
</script>
</body></html>
EOF
browse --dump-dom "file://$work/harness.html" >"$work/dom.html" ||
  fail "chromium --dump-dom failed: $(tail -5 "$work/chromium.log")"

line=$(grep -o "RESULT differ [^<]*end" "$work/dom.html")
[ -n "$line" ] || fail "differ/index.html did not load in Chromium: $(head -c 600 "$work/dom.html")"
images=$(sed 's/.* images=\([0-9]*\).*/\1/' <<<"$line")
# Four figures, the 3D still and the GIF: golden, new and diff each; the
# trajectory's overlay.
[ "${images:-0}" -eq 19 ] || fail "differ: $images images, expected 19: $line"
for expected in ' broken=0 ' ' scripts=0 ' ' fetched=0 ' ' first=file differ ' \
  ' overflow=false ' ' initial=diff ' ' diff=diff ' ' golden=golden ' ' new=new ' \
  ' side_by_side=golden+new+diff '; do
  grep -qF -- "$expected" <<<"$line" || fail "differ: expected '$expected': $line"
done

line=$(grep -o "RESULT match [^<]*end" "$work/dom.html")
[ -n "$line" ] || fail "match/index.html did not load in Chromium"
for expected in ' images=0 ' ' scripts=0 ' ' fetched=0 ' ' first=file match ' ' sections=9 '; do
  grep -qF -- "$expected" <<<"$line" || fail "match: expected '$expected': $line"
done
finish snapshot_html_chromium_test
