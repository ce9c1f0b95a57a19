#!/usr/bin/env bash
# The run cache outside the tree, end to end with the real DEM: a campaign writes its dataset
# and run manifest into the default cache folder ($VIBCON_CACHE_DIR); `cache check` finds every
# run; with the cache gone it names the missing runs and fails; `cache rebuild` reruns them from
# the manifest alone and the rebuilt time series are byte for byte those of the first runs; two
# campaigns on one cache at once compute each point once.
# Usage: run_cache.sh <vibcon executable>
set -eu
. "$(dirname "$0")/test_helpers.sh"
cd "$work"
export VIBCON_CACHE_DIR=$work/cache

printf 'name = "tiny-cell"\nseed = 1\n[dem]\nduration_s = 0.02\nperiodic = true\nperiodic_pitches = 1\n' > c.toml
printf 'periodic_width_mm = 0.4\nthreads = 1\n[defaults]\nbed_depth_mm = 0.6\n[[group]]\nname = "a"\n' >> c.toml
printf 'points = [{amplitude_mm = 0.4}, {amplitude_mm = 0.2}]\n' >> c.toml
"$vibcon" campaign c.toml -o d.json --manifest m.json -q
[ "$("$vibcon" cache path)" = "$work/cache" ] || fail "cache path ignores VIBCON_CACHE_DIR"
[ "$(find cache -name timeseries.csv | wc -l)" = 2 ] || fail "the runs are not in the default cache"
"$vibcon" cache check m.json | grep -q "2 runs, 2 match the cache" || fail "check of a complete cache"

mv cache cache-gone
set +e
out=$("$vibcon" cache check m.json 2>&1); rc=$?
set -e
[ "$rc" = 1 ] || fail "check of an empty cache exited $rc"
grep -q "a-01 *missing" <<<"$out" || fail "check does not name the missing run: $out"

"$vibcon" cache rebuild m.json -q | grep -q "2 runs, 2 match the cache" || fail "rebuild"
[ "$(cat cache/*/timeseries.csv | md5sum)" = "$(cat cache-gone/*/timeseries.csv | md5sum)" ] \
  || fail "rebuilt time series differ from the first runs"

# A campaign file edited after its manifest was written is refused before anything runs.
sed -i 's/amplitude_mm = 0.2/amplitude_mm = 0.3/' c.toml
set +e
out=$("$vibcon" cache rebuild m.json -q 2>&1); rc=$?
set -e
[ "$rc" = 2 ] || fail "rebuild against an edited campaign exited $rc"
grep -q "runs\[1\]" <<<"$out" || fail "rebuild does not name the changed run: $out"
# Two campaigns on one cache at once: every point is computed by one of them only, and the
# cache they leave holds every run once, as a manifest written afterwards checks.
printf 'name = "pair"\nseed = 1\n[dem]\nduration_s = 0.01\nperiodic = true\nperiodic_pitches = 1\n' > p.toml
printf 'periodic_width_mm = 0.4\nthreads = 1\n[defaults]\nbed_depth_mm = 0.6\n[[group]]\nname = "b"\n' >> p.toml
printf 'points = [{amplitude_mm = 0.2}, {amplitude_mm = 0.3}, {amplitude_mm = 0.4}, {amplitude_mm = 0.5}]\n' >> p.toml
"$vibcon" campaign p.toml -o p1.json > one.log &
"$vibcon" campaign p.toml -o p2.json > two.log
wait
ran=$(cat one.log two.log | grep -c ' ran ' || true)
[ "$ran" = 4 ] || fail "two campaigns on one cache ran $ran runs for 4 points: $(cat one.log two.log)"
"$vibcon" campaign p.toml -o p3.json --manifest p3m.json --cached-only -q
"$vibcon" cache check p3m.json | grep -q "4 runs, 4 match the cache" || fail "the shared cache after two campaigns"
echo "run_cache: 1 passed, 0 failed"
