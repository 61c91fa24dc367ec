#!/usr/bin/env bash
# Runs the real window under Xvfb through a scripted sequence (change lambda,
# colour by height, pause, screenshot, save checkpoint and scenario, quit)
# and checks what it left. Usage: gui_smoke_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! command -v xvfb-run >/dev/null; then
  echo "xvfb-run is missing: ./setup.sh installs it (package xvfb)"
  exit 1
fi
cat > small.json <<'JSON'
{ "mesh": {"nx": 32, "ny": 32, "nz": 5}, "perturbation": {"amplitude": 0.01} }
JSON
timeout 180 xvfb-run -a -s "-screen 0 1280x720x24" "$sulci" --scenario small.json --script \
  "steps 100; lambda 0.6; field height; steps 20; pause; frames 5; screenshot shot.png; save state.ckpt; \
   scenario saved.json; run; mold hex; steps 50; scenario molded.json; release; ramp 0.62 0.02; wait; \
   scenario ramped.json; preset 4; frames 10; run; steps 10; scenario preset.json; frames 30; quit" > log.txt 2>&1
rc=$?
passed=0
failed=0
check() {
  if eval "$2"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $1"; fi
}
check "the window exits cleanly (rc $rc)" "[ $rc -eq 0 ]"
check "the screenshot is a PNG" "[ \"\$(head -c 4 shot.png 2>/dev/null | tail -c 3)\" = PNG ]"
# IHDR: width and height as big-endian 32-bit numbers at bytes 16..23.
size=$(od -An -tu1 -j16 -N8 shot.png 2>/dev/null | tr -s ' ')
check "the screenshot is 1280 x 720 (got $size)" "[ \"$size\" = ' 0 0 5 0 0 0 2 208' ]"
check "the screenshot is not blank" "[ \$(stat -c %s shot.png) -gt 40000 ]"
check "the saved scenario has the new lambda" "grep -q '\"lambda_x\": 0.6' saved.json"
# The state owns the stretch: analyse reads it from the checkpoint's state.
"$sulci" analyse state.ckpt --out analysed > /dev/null 2>&1
check "the checkpoint's state holds the new lambda" "grep -Eq '\"lambda_x\": 0\.(6\b|59999)' analysed/analysis.json"
check "the mold pressed from the script is in the scenario" "grep -q '\"pattern\": \"hex\"' molded.json"
check "the scripted ramp ended at its target" "grep -q '\"lambda_x\": 0.62' ramped.json"
check "the plane-strain preset loads (lambda_y = 1)" "grep -q '\"lambda_y\": 1.0' preset.json"
check "the paper's Fig. 4 preset runs its ramp" "grep -q '\"kind\": \"ramp\"' preset.json"
check "the preset is sized for the window" "grep -q '\"nx\": 64' preset.json"
check "the checkpoint renders headless" "\"$sulci\" render state.ckpt --out again.png --width 160 --height 120 2>/dev/null"
check "a bad script is refused" "! \"$sulci\" --script 'jump 3' 2>/dev/null"
[ $failed -eq 0 ] || cat log.txt
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
