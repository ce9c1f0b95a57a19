#!/usr/bin/env bash
# A campaign spread over shards, as a cluster's job array runs it, end to end with the real DEM:
# two shards (--shard 1/2, 2/2) run at once as two processes on one cache, each computing its
# own points; --merge then writes the dataset the one-process campaign writes (the provenance
# stamps aside) from runs whose time series are byte for byte the one-process runs'; a merge
# with a point unfinished names it, exits 1 and writes nothing; a shard killed in the middle of
# a point and started again reads its finished point from the cache and resumes only the one it
# was killed in. Prints the time each stage took.
# Usage: campaign_shards.sh <vibcon executable>
set -eu
. "$(dirname "$0")/test_helpers.sh"
cd "$work"
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f s", b - a }'; }

# Four points of a tiny periodic cell, with checkpoints often enough to catch a run between two.
printf 'name = "shards"\nseed = 1\n[dem]\nduration_s = 0.02\ncheckpoint_interval_s = 0.002\n' > c.toml
printf 'periodic = true\nperiodic_pitches = 1\nperiodic_width_mm = 0.4\nthreads = 1\n' >> c.toml
printf '[defaults]\nbed_depth_mm = 0.6\n[[group]]\nname = "a"\n' >> c.toml
printf 'points = [{amplitude_mm = 0.2}, {amplitude_mm = 0.3}, {amplitude_mm = 0.4}, {amplitude_mm = 0.5}]\n' >> c.toml
key() { "$vibcon" campaign c.toml --list | awk -v id="$1" '$1 == id { print $3 }'; }

# The same dataset, the same points in the same order and the same numbers; only the stamps
# of when, by which command and from which commit it was made may differ, and each run's own
# wall time (the two caches computed their runs separately).
same_dataset() {
  python3 - "$1" "$2" <<'PY'
import json, sys
def body(path):
    d = json.load(open(path))
    for stamp in ("created_utc", "command", "commit"):
        d["provenance"].pop(stamp, None)
    for p in d["points"]:
        p.pop("dem_wall_time_s", None)
    return d
a, b = body(sys.argv[1]), body(sys.argv[2])
if a != b:
    sys.exit("datasets differ: %s vs %s" % (json.dumps(a)[:400], json.dumps(b)[:400]))
if [p["id"] for p in a["points"]] != ["a-01", "a-02", "a-03", "a-04"]:
    sys.exit("points missing or out of order: %s" % [p["id"] for p in a["points"]])
PY
}
same_time_series() {  # every run of cache $1 has the time series of the same run in cache $2
  for id in a-01 a-02 a-03 a-04; do
    k=$(key "$id")
    cmp -s "$1/$k/timeseries.csv" "$2/$k/timeseries.csv" || fail "$id: time series of $1 and $2 differ"
  done
}

t=$(now)
"$vibcon" campaign c.toml --cache one --jobs 1 -o one.json -q
echo "one process, 4 points: $(elapsed "$t")"

# --jobs 2: two processes at once, each a shard of the points, then the dataset as one process.
t=$(now)
"$vibcon" campaign c.toml --cache jobs --jobs 2 -o jobs.json > jobs.log
echo "--jobs 2, 4 points: $(elapsed "$t")"
grep -q "2 points at a time" jobs.log || fail "--jobs 2 did not say it runs 2 points at a time: $(cat jobs.log)"
[ "$(grep -c '^\[process 1: .* ran ' jobs.log)" = 2 ] && [ "$(grep -c '^\[process 2: .* ran ' jobs.log)" = 2 ] \
  || fail "--jobs 2 did not run two points in each process: $(cat jobs.log)"
same_dataset one.json jobs.json || fail "the --jobs 2 dataset is not the one-process campaign's"
same_time_series one jobs

t=$(now)
"$vibcon" campaign c.toml --cache shared --shard 1/2 > s1.log &
first=$!
"$vibcon" campaign c.toml --cache shared --shard 2/2 > s2.log
wait "$first" || fail "shard 1/2 exited $?"
echo "two shards at once, 2 points each: $(elapsed "$t")"
[ "$(grep -c ' ran ' s1.log)" = 2 ] && grep -q 'a-01 *ran' s1.log && grep -q 'a-03 *ran' s1.log \
  || fail "shard 1/2 did not run a-01 and a-03 alone: $(cat s1.log)"
[ "$(grep -c ' ran ' s2.log)" = 2 ] && grep -q 'a-02 *ran' s2.log && grep -q 'a-04 *ran' s2.log \
  || fail "shard 2/2 did not run a-02 and a-04 alone: $(cat s2.log)"
grep -q "no dataset" s1.log || fail "a shard's summary does not say it wrote no dataset: $(cat s1.log)"
[ ! -e d.json ] || fail "a shard wrote a dataset"

t=$(now)
"$vibcon" campaign c.toml --cache shared --merge -o merged.json -q
echo "merge: $(elapsed "$t")"
same_dataset one.json merged.json || fail "the merged dataset is not the one-process campaign's"
same_time_series one shared

# A merge with a point missing: exit 1, the point named, nothing written.
mv "shared/$(key a-04)" a-04-aside
set +e
out=$("$vibcon" campaign c.toml --cache shared --merge -o partial.json 2>&1); rc=$?
set -e
[ "$rc" = 1 ] || fail "merge with a point missing exited $rc: $out"
grep -q "1 of 4 points are not finished" <<<"$out" && grep -q "a-04 *$(key a-04)" <<<"$out" \
  || fail "merge does not name the missing point: $out"
[ ! -e partial.json ] || fail "merge with a point missing wrote a dataset"

# Shard 1/2 killed while it runs its second point (a-03), after a checkpoint of it.
k1=$(key a-01) k3=$(key a-03)
t=$(now)
"$vibcon" campaign c.toml --cache killed --shard 1/2 > k1.log &
victim=$!
# Wait on the checkpoint itself, not a fixed count: a sanitizer build runs several times slower.
deadline=$(( $(date +%s) + 600 ))
while [ "$(date +%s)" -lt "$deadline" ]; do
  [ -e "killed/$k3/checkpoint.bin" ] && break
  kill -0 "$victim" 2>/dev/null || break
  sleep 0.02
done
kill -9 "$victim" 2>/dev/null || true
wait "$victim" 2>/dev/null || true
echo "shard killed in its second point after: $(elapsed "$t")"
[ -e "killed/$k1/result.json" ] || fail "the first point had not finished when the shard was killed"
[ -e "killed/$k3/checkpoint.bin" ] && [ ! -e "killed/$k3/result.json" ] \
  || fail "the shard was not killed in the middle of a-03 (lengthen the run): $(ls "killed/$k3")"
touch killed-at
sleep 0.01

t=$(now)
"$vibcon" campaign c.toml --cache killed --shard 1/2 > k2.log
echo "the killed shard again: $(elapsed "$t")"
grep -q "a-01 *cached" k2.log || fail "the restarted shard did not read a-01 from the cache: $(cat k2.log)"
grep -q "a-03 *resumed" k2.log || fail "the restarted shard did not resume a-03: $(cat k2.log)"
[ -z "$(find "killed/$k1" -newer killed-at)" ] || fail "the restarted shard rewrote the finished a-01"
"$vibcon" campaign c.toml --cache killed --shard 2/2 -q
"$vibcon" campaign c.toml --cache killed --merge -o resumed.json -q
same_dataset one.json resumed.json || fail "the dataset after a killed shard is not the one-process campaign's"
same_time_series one killed
echo "campaign_shards: 1 passed, 0 failed"
