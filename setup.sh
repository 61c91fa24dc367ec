#!/usr/bin/env bash
# Sulci set-up: installs the Debian packages it needs, builds, then runs.
#   ./setup.sh run    build Release and run the main job
#   ./setup.sh test   build with warnings as errors and run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config libeigen3-dev nlohmann-json3-dev libcli11-dev
          libgtest-dev libgmock-dev libbenchmark-dev libosmesa6-dev libgl-dev libstb-dev)

mode=${1:-}
case "$mode" in
  run|test) ;;
  *) echo "usage: ./setup.sh run | test" >&2; exit 2 ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: these Debian packages are missing. Install them, then run this again:" >&2
    echo "  sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
fi

jobs=$(nproc)
if [ "$mode" = run ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$jobs"
  out="out/default-$(date +%Y%m%d-%H%M%S)"
  echo "setup: running assets/scenarios/default.json headless into $out/ (a frame every 500 steps)"
  ./build/release/app/sulci run assets/scenarios/default.json --out "$out" --frames 500
  echo "setup: the last frame is $(ls "$out"/frames/*.png | tail -n 1)"
else
  cmake --preset ci >/dev/null
  cmake --build --preset ci -j "$jobs"
  # One test at a time: each test already uses every core through OpenMP.
  ctest --preset ci
fi
