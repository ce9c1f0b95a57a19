#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the whole test suite through ctest.
# Usage: scripts/test.sh [build-dir] [extra cmake args...]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
shift || true
# The tests open vibcon's HTML report in a headless browser.
VIBCON_WITH_BROWSER=1 scripts/setup.sh "$build_dir" "$@"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
