#!/usr/bin/env bash
# Installs the Debian packages vibcon needs, only those missing (idempotent), then configures
# and builds. Usage: scripts/setup.sh [build-dir] [extra cmake args...]
#   VIBCON_WITH_LIGGGHTS=1 also installs LIGGGHTS and Open MPI for the scale-out engine.
#   VIBCON_WITH_BROWSER=1 also installs the headless browser the report's test opens pages in.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build git pkg-config libeigen3-dev libnlopt-cxx-dev libsundials-dev
          libcli11-dev catch2 nlohmann-json3-dev libtoml11-dev gnuplot-nox)
if [ "${VIBCON_WITH_LIGGGHTS:-0}" = 1 ]; then packages+=(liggghts openmpi-bin); fi
if [ "${VIBCON_WITH_BROWSER:-0}" = 1 ]; then packages+=(chromium-headless-shell); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${1:-build}
shift || true
# Ninja keeps both cores busy across the libraries (make waits for each library before the
# next); a folder configured before keeps its generator.
generator=()
[ -f "$build_dir/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# VIBCON_TARGET=vibcon builds the command alone (the quick start); the default builds the tests
# and benchmarks too.
cmake --build "$build_dir" -j "$(nproc)" ${VIBCON_TARGET:+--target "$VIBCON_TARGET"}
