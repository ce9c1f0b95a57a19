#!/usr/bin/env bash
# `cmake --install` puts vibcon and its data under a prefix, and the installed binary finds
# its default scenario there without any environment; no run cache is installed. Usage: install.sh <build dir>
set -eu
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
[ -x "$prefix/bin/vibcon" ] || { echo "FAIL: no installed executable"; exit 1; }
[ -f "$prefix/share/vibcon/scenarios/paper.toml" ] || { echo "FAIL: no installed scenario"; exit 1; }
out=$(cd / && env -u VIBCON_DATA_DIR "$prefix/bin/vibcon" predict --json)
grep -q "\"scenario_source\": \"$prefix/share/vibcon/scenarios/paper.toml\"" <<<"$out" \
  || { echo "FAIL: installed vibcon did not use its installed data: $out"; exit 1; }
# Datasets and their run manifests are shipped; raw run caches never are.
[ -f "$prefix/share/vibcon/manifests/reference.json" ] || { echo "FAIL: no installed run manifest"; exit 1; }
cached=$(find "$prefix" \( -name checkpoint.bin -o -name timeseries.csv -o -name settled.bin \) | head -1)
[ -z "$cached" ] || { echo "FAIL: a run cache file was installed: $cached"; exit 1; }
echo "install: 1 passed, 0 failed"
