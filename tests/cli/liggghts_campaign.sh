#!/usr/bin/env bash
# A campaign through LIGGGHTS, end to end: a tiny design (two drives of one 300-sphere heap, two
# drive periods each) is interrupted while LIGGGHTS runs its second point; the restart redoes none of
# the finished runs, the second run starts from the first one's settled heap without settling,
# and the dataset goes through `calibrate` and `verify` unchanged. Exits 77 (skipped) with
# "SKIPPED: LIGGGHTS not installed" where LIGGGHTS or mpirun is missing.
# Usage: liggghts_campaign.sh <vibcon executable>
set -u
vibcon=$(realpath "$1")
real_mpirun=$(command -v mpirun || true)
if ! command -v liggghts >/dev/null || [ -z "$real_mpirun" ]; then
  echo "SKIPPED: LIGGGHTS not installed (Debian packages liggghts and openmpi-bin; VIBCON_WITH_LIGGGHTS=1 scripts/setup.sh)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# 300 spheres of 0.3 mm of a softer sand over the paper's fins in a 12 x 6 mm trough: a step of
# 3 us, so settling and two periods at 80 Hz are a few thousand steps.
cat > "$work/tiny.toml" <<'TOML'
name = "tiny"
[trough]
length_mm = 12.0
width_mm = 6.0
[drive]
amplitude_mm = 0.4
frequency_hz = 80.0
[material]
particle_shear_modulus_pa = 5.0e6
[bed]
particle_diameter_mm = 0.3
particle_count = 300
TOML
cat > "$work/tiny-campaign.toml" <<'TOML'
name = "tiny-liggghts"
base_scenario = "tiny.toml"
seed = 1
[dem]
hopper_radius_mm = 2.8
hopper_max_height_mm = 10.0
settle_max_time_s = 0.005
settle_ke_ratio = 1.0
transient_periods = 0
duration_s = 0.025
output_interval_s = 0.00125
[[group]]
name = "fit"
points = [{amplitude_mm = 0.4}]
[[group]]
name = "held"
role = "verify"
points = [{amplitude_mm = 0.3}]
TOML

# Stands in for mpirun: counts the runs; at run KILL_AT starts LIGGGHTS and then presses Ctrl-C
# (SIGINT to the campaign's process group, as a terminal does); else hands over to the real mpirun.
cat > "$work/mpirun" <<SH
#!/bin/sh
n=\$(cat "$work/mpirun-calls" 2>/dev/null || echo 0)
n=\$((n + 1))
echo \$n > "$work/mpirun-calls"
if [ "\$n" = "\${KILL_AT:-0}" ]; then (sleep 0.5; kill -INT -\$(cat "$work/campaign.pid")) & fi
exec "$real_mpirun" "\$@"
SH
chmod +x "$work/mpirun"
export VIBCON_MPIRUN="$work/mpirun"
campaign=(campaign "$work/tiny-campaign.toml" --engine liggghts --np 2 --cache "$work/cache" -o "$work/d.json")

# 1. Interrupted (Ctrl-C) while LIGGGHTS runs the second point: the campaign stops there once
#    LIGGGHTS has stopped, and the point is not recorded as failed.
(
  cd "$work" || exit 1
  set -m  # job control, as at a terminal: the campaign gets its own process group and SIGINT
  KILL_AT=2 "$vibcon" "${campaign[@]}" > "$work/first.out" 2>&1 &
  echo $! > "$work/campaign.pid"
  wait $!
) 2>/dev/null; rc=$?
[ "$rc" -eq 130 ] || fail "the interrupted campaign ended with rc=$rc, not 130 (SIGINT): $(cat "$work/first.out")"
grep -q "\[1/2\] fit-01  *ran" "$work/first.out" || fail "the first point did not finish before the interruption: $(cat "$work/first.out")"
grep -q "\[2/2\]" "$work/first.out" && fail "the campaign went on after the interruption: $(cat "$work/first.out")"
[ -e "$work/d.json" ] && fail "an interrupted campaign wrote its dataset"
ls "$work"/cache/*/failed.json >/dev/null 2>&1 && fail "the interrupted run was recorded as failed"
sleep 1
for pid in $(pgrep -f "liggghts -echo none -in in.vibcon"); do
  case $(readlink "/proc/$pid/cwd") in "$work"*) fail "LIGGGHTS (pid $pid) still runs after the interruption";; esac
done

# 2. The restart: one LIGGGHTS run (the interrupted point), the finished one read from the cache.
rm -f "$work/mpirun-calls"
out=$(cd "$work" && "$vibcon" "${campaign[@]}" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "resumed campaign: rc=$rc: $out"
[ "$(cat "$work/mpirun-calls" 2>/dev/null)" = "1" ] || fail "resumed campaign ran LIGGGHTS $(cat "$work/mpirun-calls" 2>/dev/null) times, not once: $out"
grep -q "\[1/2\] fit-01  *cached" <<<"$out" || fail "the finished point was not taken from the cache: $out"
grep -q "\[2/2\] held-01  *ran" <<<"$out" || fail "the interrupted point was not run again: $out"

# 3. The second point started from the first one's settled heap and did not settle.
keys=$(cd "$work" && "$vibcon" "${campaign[@]}" --list)
key1=$(awk '$1 == "fit-01" {print $3}' <<<"$keys")
key2=$(awk '$1 == "held-01" {print $3}' <<<"$keys")
grep -q "vibcon_settled" "$work/cache/$key1/liggghts/log.liggghts" || fail "the first run did not settle its heap"
grep -q "vibcon_settled" "$work/cache/$key2/liggghts/log.liggghts" && fail "the second run settled again"
grep -q "^read_restart start.restart" "$work/cache/$key2/liggghts/in.vibcon" || fail "the second deck does not read the settled heap"
python3 - "$work" "$key1" "$key2" <<'PY' || fail "results or dataset are not what the LIGGGHTS campaign writes"
import json, os, sys
work, key1, key2 = sys.argv[1:]
first = json.load(open(f"{work}/cache/{key1}/result.json"))
second = json.load(open(f"{work}/cache/{key2}/result.json"))
assert first["settled_here"] and not second["settled_here"], (first["settled_here"], second["settled_here"])
assert os.path.dirname(second["settled_from"]).endswith("cache/settled"), second["settled_from"]
assert second["settle_time_s"] == first["settle_time_s"]
for r in (first, second):
    assert r["provenance"]["engine"] == "liggghts" and r["provenance"]["engine_version"].startswith("LIGGGHTS"), r["provenance"]
    assert r["steps"] > 1000 and r["measured_periods"] == 2 and r["particles_final"] == 300
d = json.load(open(f"{work}/d.json"))
assert d["provenance"]["engine"] == "liggghts" and d["provenance"]["mpi_ranks"] == 2, d["provenance"]
assert [p["id"] for p in d["points"]] == ["fit-01", "held-01"] and not d["failed"], d
assert d["points"][0]["v_c_mm_s"] == first["conveying_velocity_mm_s"]
PY

# 4. Run again: nothing to do.
rm -f "$work/mpirun-calls"
out=$(cd "$work" && "$vibcon" "${campaign[@]}" 2>&1); rc=$?
[ "$rc" -eq 0 ] && [ ! -e "$work/mpirun-calls" ] || fail "a finished campaign ran LIGGGHTS again: $out"

# 5. The embedded engine does not see the LIGGGHTS runs as its own.
ekey1=$(cd "$work" && "$vibcon" campaign "$work/tiny-campaign.toml" --cache "$work/cache" -o "$work/e.json" --list | awk '$1 == "fit-01" {print $3}')
[ -n "$ekey1" ] && [ "$ekey1" != "$key1" ] || fail "the embedded and the LIGGGHTS run share the cache key $key1"

# 6. The LIGGGHTS dataset through calibrate and verify, as any dataset.
out=$("$vibcon" calibrate -m single-body -d "$work/d.json" --free friction_factor --starts 1 --global-evaluations 10 \
  --local-evaluations 5 --max-periods 50 -o "$work/cal.json" 2>&1); rc=$?
[ "$rc" -eq 0 ] && [ -s "$work/cal.json" ] || fail "calibrate on the LIGGGHTS dataset: rc=$rc: $out"
grep -q "DEM engine liggghts LIGGGHTS" <<<"$out" || fail "calibrate does not name the dataset's DEM engine: $out"
grep -q '"liggghts LIGGGHTS' "$work/cal.json" || fail "the calibration's provenance does not name the DEM engine"
out=$("$vibcon" verify -d "$work/d.json" -m single-body --calibration "single-body=$work/cal.json" --json "$work/v.json" 2>&1); rc=$?
[ "$rc" -eq 0 ] && [ -s "$work/v.json" ] || fail "verify on the LIGGGHTS dataset: rc=$rc: $out"
grep -q "held-01" <<<"$out" || fail "verify did not check the held-out LIGGGHTS point: $out"
grep -q "DEM engine liggghts LIGGGHTS" <<<"$out" || fail "verify does not name the dataset's DEM engine: $out"

if [ "$failures" -ne 0 ]; then exit 1; fi
echo "liggghts campaign: all checks passed"
