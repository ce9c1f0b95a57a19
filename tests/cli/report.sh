#!/bin/bash
# vibcon report: the page holds the prediction predict gives, one figure per map, line, DEM
# snapshot and parity plot, nothing it would fetch, unique ids, the DEM run's own numbers, and
# the same page for the same input; a DEM run of another design and bad options are refused
# with nothing written.
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/test_helpers.sh"
cd "$work"

figures() { grep -c '<figure' "$1"; }
check_self_contained() {
  local page=$1
  # The only script is the inert provenance block; nothing is loaded from anywhere.
  [ "$(grep -c '<script' "$page")" = 1 ] || fail "$page: more than the provenance script block"
  grep -q '<script type="application/json" id="provenance">' "$page" || fail "$page: no provenance block"
  if grep -q -E '<(img|link|iframe|object|embed)\b|(src|href)="https?:' "$page"; then fail "$page: refers to something outside it"; fi
  local dup
  dup=$(grep -o -E "id=[\"'][^\"']+[\"']" "$page" | sort | uniq -d | head -3)
  [ -z "$dup" ] || fail "$page: ids used twice: $dup"
}

# The default predictor at the paper's point.
"$vibcon" report -q -o plain.html >report.log 2>&1 || { cat report.log; fail "report of the paper's point"; }
[ -s plain.html ] || fail "no page written"
check_self_contained plain.html
# A map, six lines through the design (A, f, theta, tan alpha, tan beta, h_F) and the parity plot.
[ "$(figures plain.html)" = 8 ] || fail "expected 8 figures, found $(figures plain.html)"
for section in "The design" "The prediction" "Around the design" "Through the design" "How far the predictor is from the DEM" "Provenance"; do
  grep -q "<h2>$section</h2>" plain.html || fail "no section '$section'"
done
if grep -q "The DEM check" plain.html; then fail "a DEM section without a DEM run"; fi
# Every figure is an inline SVG with content.
[ "$(grep -c '<svg' plain.html)" = 8 ] || fail "a figure without its SVG"
# The page's v_c is predict's.
vc=$("$vibcon" predict --json | python3 -c 'import json,sys; print("%+.3f" % json.load(sys.stdin)["conveying_velocity_mm_s"])')
grep -q "<td>v_c</td><td>$vc mm/s" plain.html || fail "the page's v_c is not predict's $vc"
grep -q "held-out DEM runs at Gamma" plain.html || fail "no error band for the shipped predictor"
# Same input, same page, but for when and by which command line it was made.
"$vibcon" report -q -o again.html >/dev/null 2>&1 || fail "second report"
strip() { grep -v -E 'created_utc|"command"|<td>command</td>' "$1"; }
cmp -s <(strip plain.html) <(strip again.html) || fail "the same input gave another page"

# Other parameters than the verified ones: no error band claimed.
"$vibcon" report -q -m layered --param layers=2 -o params.html >/dev/null 2>&1 || fail "report with --param"
grep -q "No error band" params.html || fail "an error band claimed for parameters the record did not verify"
grep -q "No parity plot" params.html || fail "a parity plot claimed for parameters the record did not verify"

# Low fins: half their height gives a pitch under a grain, which the scenario refuses; the
# line through the design leaves those values out and says so.
"$vibcon" report -q --fin-height-mm 0.05 -o low-fins.html >/dev/null 2>&1 || fail "report of low fins"
grep -q "values beyond the variable&#39;s valid range left out" low-fins.html || fail "values left out of a line without a word"

# A DEM run of the design, with snapshots.
dem=(dem --particles 120 --hopper-radius-mm 0.6 --threads 1 --duration-s 0.03 --vtk-interval-s 0.015 -q -o demrun)
"$vibcon" "${dem[@]}" >dem.log 2>&1 || { cat dem.log; fail "the DEM run"; }
"$vibcon" report -q --dem demrun -o dem.html >/dev/null 2>&1 || fail "report with --dem"
check_self_contained dem.html
grep -q "<h2>The DEM check</h2>" dem.html || fail "no DEM section"
[ "$(figures dem.html)" = 10 ] || fail "expected 10 figures with the DEM's first and last snapshot, found $(figures dem.html)"
dem_vc=$(python3 -c 'import json; print("%+.3f" % json.load(open("demrun/result.json"))["conveying_velocity_mm_s"])')
grep -q "<td>v_c \[mm/s\]</td><td>$dem_vc" dem.html || fail "the page's DEM v_c is not the run's $dem_vc"
particles=$(python3 -c 'import json; print(json.load(open("demrun/result.json"))["particles_initial"])')
grep -q "snapshot of the run (particles_[0-9]*.vtk, $particles particles)" dem.html || fail "snapshot caption without the run's $particles particles"
# The circles drawn are the particles of the snapshot (gnuplot writes one element per circle).
grep -q "bed.particle_count" dem.html || fail "the run's other particle count not noted"

failures=0
passed=0
expect_refused "DEM run of another design" "drive.amplitude_mm" report --amplitude-mm 0.5 --dem "$work/demrun" -o r.html
expect_refused "no DEM run there" "--dem" report --dem "$work/nothing" -o r.html
expect_refused "span zero" "--span" report --span 0 -o r.html
expect_refused "span too wide" "--span" report --span 0.95 -o r.html
expect_refused "map of two points" "--map-points" report --map-points 2 -o r.html
expect_refused "line of 200 points" "--line-points" report --line-points 200 -o r.html
expect_refused "negative threads" "--threads" report --threads -1 -o r.html
expect_refused "folder missing" "--output" report -o "$work/missing/r.html"
expect_refused "bad design value" "amplitude" report --amplitude-mm -1 -o r.html
echo "report: $passed refusals right, $failures wrong"
[ "$failures" = 0 ] || exit 1
echo "report: all checks passed"
