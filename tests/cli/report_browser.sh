#!/bin/bash
# vibcon report in a real browser (Debian's chromium-headless-shell): the page opens with no
# console error, every figure's SVG has a drawn size and drawn content, and a screenshot of the
# page is left as the test's output. Skipped (77) where the browser is not installed.
# Usage: report_browser.sh VIBCON SCREENSHOT.png
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/test_helpers.sh"
screenshot=$2
browser=$(command -v chromium-headless-shell || command -v chromium || true)
[ -n "$browser" ] || { echo "SKIP: no chromium-headless-shell (scripts/setup.sh installs it for the tests)"; exit 77; }
cd "$work"
browse() {
  # No sandbox: CI runs as root, where chromium refuses its sandbox. No network is needed.
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-first-run --allow-file-access-from-files \
    --enable-logging=stderr --v=0 "$@"
}

# Judges every figure of the page inside the browser, after layout, and writes the verdict
# into the checker's own DOM for --dump-dom to print.
cat >checker.html <<'EOF'
<!DOCTYPE html><html><body><pre id="verdict">not run</pre>
<iframe id="page" src="page.html" style="width:1280px;height:900px"></iframe>
<script>
document.getElementById('page').addEventListener('load', () => {
  const doc = document.getElementById('page').contentDocument;
  const lines = [];
  let good = 0;
  const figures = doc ? doc.querySelectorAll('figure') : [];
  figures.forEach((f, k) => {
    const svg = f.querySelector('svg');
    const box = svg ? svg.getBoundingClientRect() : {width: 0, height: 0};
    const drawn = svg ? svg.querySelectorAll('path, circle, rect, polygon, polyline, line, use, text').length : 0;
    const ok = box.width > 200 && box.height > 100 && drawn > 20;
    good += ok ? 1 : 0;
    lines.push('figure ' + (k + 1) + ' ' + Math.round(box.width) + 'x' + Math.round(box.height) + ' ' + drawn +
               ' elements ' + (ok ? 'ok' : 'EMPTY'));
  });
  lines.push('VERDICT ' + good + ' of ' + figures.length + ' figures drawn');
  document.getElementById('verdict').textContent = lines.join('\n');
});
</script></body></html>
EOF

"$vibcon" dem --particles 120 --hopper-radius-mm 0.6 --threads 1 --duration-s 0.03 --vtk-interval-s 0.015 -q -o demrun \
  >dem.log 2>&1 || { cat dem.log; fail "the DEM run"; }
"$vibcon" report -q --dem demrun -o page.html >report.log 2>&1 || { cat report.log; fail "report"; }
expected=$(grep -c '<figure' page.html)
[ "$expected" -ge 10 ] || fail "the page has $expected figures, expected the 10 of a report with a DEM check"

browse --virtual-time-budget=20000 --dump-dom "file://$work/checker.html" >dom.txt 2>browser.log
verdict=$(grep -o "VERDICT [0-9]* of [0-9]* figures drawn" dom.txt)
grep "^figure " dom.txt
echo "$verdict"
[ "$verdict" = "VERDICT $expected of $expected figures drawn" ] || { tail -20 browser.log; fail "not every figure has content"; }

# The check sees an empty figure: the same page with the first figure's drawing removed.
cp page.html full.html
python3 -c '
import re, sys
page = open("full.html").read()
start = page.index("<svg"); end = page.index("</svg>", start)
open("page.html", "w").write(page[:page.index(">", start) + 1] + page[end:])'
browse --virtual-time-budget=20000 --dump-dom "file://$work/checker.html" >dom-empty.txt 2>/dev/null
grep -q "VERDICT $((expected - 1)) of $expected figures drawn" dom-empty.txt || fail "the figure check did not see an emptied figure"
cp full.html page.html

# The page alone: any console message at error level (a script error, a resource it failed to
# load) fails. Proven able to fail on a page that loads a missing image.
console_errors() { grep -E 'CONSOLE|Failed to load|ERR_FILE_NOT_FOUND' "$1" | grep -v -E 'dbus|Fontconfig' || true; }
browse --virtual-time-budget=5000 --dump-dom "file://$work/page.html" >/dev/null 2>page.log
errors=$(console_errors page.log)
[ -z "$errors" ] || fail "console errors on the page: $errors"
printf '<!DOCTYPE html><html><body><img src="missing.png"><script>undefined_function();</script></body></html>\n' >broken.html
browse --virtual-time-budget=5000 --dump-dom "file://$work/broken.html" >/dev/null 2>broken.log
[ -n "$(console_errors broken.log)" ] || fail "the console check did not see the errors of a broken page"

mkdir -p "$(dirname "$screenshot")"
rm -f "$screenshot"
browse --window-size=1280,6000 --screenshot="$screenshot" "file://$work/page.html" >/dev/null 2>shot.log
[ -s "$screenshot" ] || { tail -5 shot.log; fail "no screenshot"; }
size=$(stat -c %s "$screenshot")
[ "$size" -gt 50000 ] || fail "the screenshot is $size bytes: a blank page?"
echo "report_browser: all $expected figures drawn, no console error, screenshot $screenshot ($size bytes)"
