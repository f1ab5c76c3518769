#!/usr/bin/env bash
# report.html in a real browser (headless Chromium): a run report, a
# comparison and a sweep's page load with every image decoded, no script and no outside
# request; the page keeps its layout (at most 960 px of text column,
# figures at full width, no horizontal overflow); and a screenshot of it is
# a real page, not a blank one. A harness page in the temporary folder loads
# each report in an iframe and writes what it measured into its own DOM,
# which --dump-dom prints. Exits 77 (skipped) only when Chromium is absent,
# and fails then under SAFETRACK_REQUIRE_ALL (CI).
# Needs SAFETRACK (the binary); CHROMIUM may name the browser.
set -u
. "$(dirname "$0")/cli_lib.sh"
. "$(dirname "$0")/chromium_lib.sh"
need_chromium report_html_chromium_test

expect_exit 0 "run" -- "$SAFETRACK" run --no-timing --steps 80 --out "$work/cec" -q
expect_exit 0 "run p" -- "$SAFETRACK" run --no-timing --steps 80 --controller p --no-report --out "$work/p" -q
expect_exit 0 "compare" -- "$SAFETRACK" report "$work/p" "$work/cec" --out "$work/cmp" -q
# A sweep's page: a wide summary table (axis columns, counts' zero shares),
# the paired comparison and the sweep's figures.
cat >"$work/sweep.toml" <<'TOML'
name = "page"
seeds = 3
set = ["time.duration=10"]
metrics = ["position_error_mean", "collisions", "min_clearance", "control_effort"]
baseline = "p"
columns = ["cec.gamma", "cec.Q"]
[[case]]
name = "p"
set = ["controller.kind=p"]
[[case]]
name = "cec with a long name"
set = ["controller.kind=cec"]
TOML
expect_exit 0 "sweep" -- "$SAFETRACK" sweep "$work/sweep.toml" --no-timing --keep-runs --out "$work/sweep" -q
expect_exit 0 "sweep page" -- "$SAFETRACK" report "$work/sweep" -q

# One iframe per report; on its load event (which waits for every image)
# the harness records, per report: images, those not decoded, scripts,
# resources fetched, the text column's width, the narrowest figure's width
# against the column, and whether the page overflows sideways.
cat >"$work/harness.html" <<'EOF'
<!DOCTYPE html>
<html><body>
<pre id="result"></pre>
<iframe id="cec" src="cec/report.html" style="width:1280px;height:900px"></iframe>
<iframe id="cmp" src="cmp/report.html" style="width:1280px;height:900px"></iframe>
<iframe id="sweep" src="sweep/report.html" style="width:1280px;height:900px"></iframe>
<script>
const frames = ['cec', 'cmp', 'sweep'];
let loaded = 0;
function check(name) {
  const frame = document.getElementById(name);
  let line;
  try {
    const doc = frame.contentDocument;
    const images = Array.from(doc.images);
    const broken = images.filter(i => !(i.complete && i.naturalWidth > 0));
    const main = doc.querySelector('main');
    const style = frame.contentWindow.getComputedStyle(main);
    const column = main.clientWidth - parseFloat(style.paddingLeft) -
                   parseFloat(style.paddingRight);
    const figures = Array.from(doc.querySelectorAll('figure[id^="fig-"] img'));
    const narrowest = Math.min(...figures.map(i => i.getBoundingClientRect().width));
    line = name + ' images=' + images.length + ' broken=' + broken.length +
        ' figures=' + figures.length +
        ' scripts=' + doc.scripts.length +
        ' fetched=' + frame.contentWindow.performance
                           .getEntriesByType('resource').length +
        ' main=' + Math.round(main.getBoundingClientRect().width) +
        ' full_width=' + (figures.length > 0 && narrowest >= column - 4) +
        ' overflow=' + (doc.documentElement.scrollWidth > 1280) +
        ' broken_alt=[' + broken.map(i => i.alt).join('; ') + ']';
  } catch (error) {
    line = name + ' error=' + error;
  }
  document.getElementById('result').textContent += 'RESULT ' + line + '\n';
}
for (const name of frames) {
  document.getElementById(name).addEventListener('load', () => check(name));
}
</script>
</body></html>
EOF
browse --dump-dom "file://$work/harness.html" >"$work/dom.html" ||
  fail "chromium --dump-dom failed: $(tail -5 "$work/chromium.log")"
for name in cec cmp sweep; do
  line=$(grep -o "RESULT $name [^<]*" "$work/dom.html")
  [ -n "$line" ] || { fail "$name/report.html did not load in Chromium: $(head -c 600 "$work/dom.html")"; continue; }
  images=$(sed 's/.* images=\([0-9]*\).*/\1/' <<<"$line")
  figures=$(sed 's/.* figures=\([0-9]*\).*/\1/' <<<"$line")
  gifs=$(case $name in cmp) echo 2 ;; sweep) echo 0 ;; *) echo 1 ;; esac)
  least=$([ "$name" = sweep ] && echo 2 || echo 4)
  [ "$figures" -ge "$least" ] || fail "$name: $figures figures in the page: $line"
  [ "$images" -eq $((figures + gifs)) ] || fail "$name: $images images, expected $figures figures and $gifs GIF(s): $line"
  grep -q ' broken=0 ' <<<"$line" || fail "$name: images missing: $line"
  grep -q ' scripts=0 ' <<<"$line" || fail "$name: the page has scripts: $line"
  grep -q ' fetched=0 ' <<<"$line" || fail "$name: the page fetched resources: $line"
  grep -q ' full_width=true ' <<<"$line" || fail "$name: figures narrower than the column: $line"
  grep -q ' overflow=false ' <<<"$line" || fail "$name: the page overflows sideways: $line"
  main=$(sed 's/.* main=\([0-9]*\).*/\1/' <<<"$line")
  [ "$main" -le 960 ] && [ "$main" -ge 800 ] || fail "$name: text column $main px wide: $line"
done

# A screenshot of the run report, then the browser itself measures it: the
# PNG goes into a canvas (as a data: URI, so the canvas is not tainted) and
# the share of pixels unlike the most common colour and the number of
# distinct colours must be those of a page with text and figures.
browse --screenshot="$work/shot.png" --window-size=1280,2400 "file://$work/cec/report.html" ||
  fail "chromium --screenshot failed: $(tail -5 "$work/chromium.log")"
head -c 8 "$work/shot.png" 2>/dev/null | grep -q PNG || fail "the screenshot is not a PNG"
{
  printf '<!DOCTYPE html><html><body><pre id="result"></pre><img id="shot" src="data:image/png;base64,'
  base64 -w0 "$work/shot.png"
  cat <<'EOF'
"><script>
const image = document.getElementById('shot');
function measure() {
  const canvas = document.createElement('canvas');
  canvas.width = image.naturalWidth;
  canvas.height = image.naturalHeight;
  const context = canvas.getContext('2d');
  context.drawImage(image, 0, 0);
  const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
  const counts = new Map();
  for (let i = 0; i < data.length; i += 4) {
    const key = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const top = Math.max(...counts.values());
  const pixels = data.length / 4;
  document.getElementById('result').textContent = 'SHOT width=' +
      canvas.width + ' height=' + canvas.height + ' colors=' + counts.size +
      ' other_permille=' + Math.round(1000 * (pixels - top) / pixels) + ' end';
}
if (image.complete) measure(); else image.addEventListener('load', measure);
</script></body></html>
EOF
} >"$work/measure.html"
browse --dump-dom "file://$work/measure.html" >"$work/measure_dom.html" ||
  fail "chromium could not measure the screenshot: $(tail -5 "$work/chromium.log")"
shot=$(grep -o 'SHOT [^<]*end' "$work/measure_dom.html")
[ -n "$shot" ] || fail "the screenshot was not measured: $(head -c 300 "$work/measure_dom.html")"
grep -q 'width=1280 height=2400 ' <<<"$shot" || fail "screenshot size: $shot"
colors=$(sed 's/.* colors=\([0-9]*\).*/\1/' <<<"$shot")
other=$(sed 's/.* other_permille=\([0-9]*\).*/\1/' <<<"$shot")
[ "${colors:-0}" -ge 64 ] || fail "the screenshot has only ${colors:-0} colours (blank page?): $shot"
[ "${other:-0}" -ge 100 ] || fail "the screenshot is ${other:-0}‰ not background (blank page?): $shot"
[ -n "${SCREENSHOT_OUT:-}" ] && cp "$work/shot.png" "$SCREENSHOT_OUT"

finish report_html_chromium_test
