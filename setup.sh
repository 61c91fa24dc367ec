#!/usr/bin/env bash
# Sulci set-up: installs the Debian packages it needs, builds, then runs.
#   ./setup.sh run    build Release and run the main job
#   ./setup.sh test   build with warnings as errors and run the whole test suite
#   ./setup.sh check  the unit tests under ASan+UBSan, the thread hand-off test
#                     under TSan, and each libFuzzer target for a bounded time
#   ./setup.sh report [EXPERIMENT...]  build Release, run the paper's experiments
#                     and write docs/reproduction.md (tools/reproduce.sh; hours)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config libeigen3-dev nlohmann-json3-dev libcli11-dev
          libgtest-dev libgmock-dev libbenchmark-dev libosmesa6-dev libgl-dev libstb-dev
          libglfw3-dev libimgui-dev xvfb xauth parallel clang-format zlib1g-dev ffmpeg python3
          fonts-dejavu-core)
# VTK's own reader checks the ParaView files in the tests.
[ "${1:-}" = test ] && PACKAGES+=(python3-vtk9)
[ "${1:-}" = check ] && PACKAGES+=(clang libclang-rt-14-dev libomp-14-dev)
[ "${1:-}" = report ] && PACKAGES+=(gnuplot-nox)

mode=${1:-}
case "$mode" in
  run|test|check|report) ;;
  *) echo "usage: ./setup.sh run | test | check | report [EXPERIMENT...]" >&2; exit 2 ;;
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
if [ "$mode" = report ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$jobs"
  shift
  exec tools/reproduce.sh "$@"
elif [ "$mode" = run ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$jobs"
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "setup: opening the Sulci window (close it to finish)"
    exec ./build/release/app/sulci
  fi
  out="out/default-$(date +%Y%m%d-%H%M%S)"
  echo "setup: no display for the window; running assets/scenarios/default.json headless into $out/"
  echo "setup: (a frame every 500 steps; about 30 seconds on 2 cores)"
  ./build/release/app/sulci run assets/scenarios/default.json --out "$out" --frames 500
  echo "setup: the last frame is $(ls "$out"/frames/*.png | tail -n 1)"
elif [ "$mode" = test ]; then
  cmake --preset ci >/dev/null
  cmake --build --preset ci -j "$jobs"
  # One test at a time: each test already uses every core through OpenMP.
  ctest --preset ci
else
  # Mesa's compiler caches live for the whole process; only leaks of ours count.
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt"
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  # The unit tests. The three long physics runs repeat code the quick tests
  # cover and the end-to-end scripts drive whole runs: under the sanitizers
  # they take minutes each.
  ctest --preset asan -E "SpontaneousSulci|RoughnessGrows|AbsurdTimeStep|HysteresisCycle|MoldedPattern|SulcifiedLayer|PaperBounds|cli_end_to_end|kill_and_resume|sweep_end_to_end|refine_from_end_to_end|gui_smoke|vtu_files_read_back|vtu_files_read_by_vtk|movie_end_to_end|PresetOutcomes|paper_study_bounds"
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan -j "$jobs"
  ctest --preset tsan
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "$jobs"
  seconds=${SULCI_FUZZ_SECONDS:-60}
  for target in scenario checkpoint sweep step_table; do
    corpus=$(mktemp -d)
    rm -f build/fuzz/${target}-*
    echo "setup: fuzzing the $target loader for $seconds s"
    ./build/fuzz/tests/fuzz/${target}_fuzzer -max_total_time="$seconds" -print_final_stats=1 \
      -artifact_prefix="build/fuzz/${target}-" "$corpus" "tests/fuzz/corpus/$target" 2>&1 |
      grep -E "^stat::number_of_executed_units|ERROR|SUMMARY|Test unit written" || true
    rm -rf "$corpus"
    if ls build/fuzz/${target}-* >/dev/null 2>&1; then
      echo "setup: the $target fuzzer failed on: $(ls build/fuzz/${target}-*)" >&2
      exit 1
    fi
  done
fi
