#!/usr/bin/env bash
# The block's cut sides in the command line: drawn by default in sulci render
# and in a run's frames, left out with --no-sides, and kept in frames.json so
# a resumed run draws its frames as it began. Usage: cut_sides_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"

cat > small.json <<'JSON'
{ "mesh": {"nx": 12, "ny": 12, "nz": 4}, "load": {"lambda_x": 0.6, "lambda_y": 0.6},
  "perturbation": {"amplitude": 0.1}, "run": {"steps": 40}, "output": {"every": 20} }
JSON
"$sulci" run small.json --out sides --quiet --frames 20 --width 96 --height 64
"$sulci" run small.json --out bare --quiet --frames 20 --width 96 --height 64 --no-sides
check "frames.json records the sides" grep -q '"sides": true' sides/frames/frames.json
check "and --no-sides" grep -q '"sides": false' bare/frames/frames.json
check "the frames differ" bash -c '! cmp -s sides/frames/frame_000001.png bare/frames/frame_000001.png'
"$sulci" render sides/state.ckpt --out with.png --width 96 --height 64 2>/dev/null
"$sulci" render sides/state.ckpt --out without.png --width 96 --height 64 --no-sides 2>/dev/null
check "sulci render draws the sides by default, --no-sides leaves them out" \
  bash -c '! cmp -s with.png without.png' 
# A resumed run goes on as the run began, with or without the sides.
"$sulci" run small.json --out bare_part --quiet --frames 20 --width 96 --height 64 --no-sides \
  --set run.steps=25
"$sulci" resume bare_part --steps 40 --quiet
check "a --no-sides run resumed draws its frames without sides" diff -r bare/frames bare_part/frames

echo "cut_sides_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
