#!/usr/bin/env bash
# The ParaView files read by VTK itself (Debian's python3-vtk9, which
# ./setup.sh test installs): the binary and ASCII exports of one checkpoint
# hold the same grid, and every file of a run's series.pvd reads. Skipped
# (exit 77) where VTK's python module is missing. Usage: vtk_reader_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
check_script="$(dirname "$(realpath "$0")")/../tools/vtk_read_check.py"
# Debian's interpreter is the one python3-vtk9 installs into.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" -c "import vtk" 2>/dev/null || { echo "vtk_reader_test: SKIPPED: no python3-vtk9"; exit 77; }
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"

cat > small.json <<'JSON'
{ "mesh": {"kind": "hex", "nx": 12, "ny": 8, "nz": 4}, "load": {"lambda_x": 0.6, "lambda_y": 0.6},
  "perturbation": {"amplitude": 0.1}, "run": {"steps": 60}, "output": {"every": 20} }
JSON
"$sulci" run small.json --out run --quiet --vtu-every 30
"$sulci" export run/state.ckpt --vtu binary.vtu 2>/dev/null
"$sulci" export run/state.ckpt --vtu ascii.vtu --ascii 2>/dev/null
check "VTK reads both exports into one grid and every file of series.pvd" \
  "$py" "$check_script" binary.vtu ascii.vtu run/series.pvd

echo "vtk_reader_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
