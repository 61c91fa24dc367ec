#!/usr/bin/env bash
# Runs the real window under Xvfb through a scripted sequence (change lambda,
# colour by height, pause, screenshot, save checkpoint and scenario, quit)
# and checks what it left; then a flat layer at 1280 x 800 for the caption,
# the colour range, the message area and frame recording, read back from the
# window's own report (script verb report) and from its screenshots
# (png_probe: the colours of a rectangle). Usage:
#   gui_smoke_test.sh PATH/TO/sulci PATH/TO/png_probe
set -u
sulci=$(realpath "$1")
probe=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! command -v xvfb-run >/dev/null; then
  echo "xvfb-run is missing: ./setup.sh installs it (package xvfb)"
  exit 1
fi
cat > small.json <<'JSON'
{ "mesh": {"nx": 32, "ny": 32, "nz": 5}, "perturbation": {"amplitude": 0.01},
  "mold": {"pattern": "square", "width": 3.0, "arm": 0.4, "stiffness": 2.0} }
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
check "the script's mold keeps the scenario's ridge width, arm and stiffness" \
  "grep -q '\"width\": 3.0' molded.json && grep -q '\"arm\": 0.4' molded.json && grep -q '\"stiffness\": 2.0' molded.json"
check "the scripted ramp ended at its target" "grep -q '\"lambda_x\": 0.62' ramped.json"
check "the plane-strain preset loads (lambda_y = 1)" "grep -q '\"lambda_y\": 1.0' preset.json"
check "the paper's Fig. 4 preset runs its ramp" "grep -q '\"kind\": \"ramp\"' preset.json"
check "the preset is sized for the window" "grep -q '\"nx\": 64' preset.json"
check "the checkpoint renders headless" "\"$sulci\" render state.ckpt --out again.png --width 160 --height 120 2>/dev/null"
check "a bad script is refused" "! \"$sulci\" --script 'jump 3' 2>/dev/null"

# --- A flat layer at 1280 x 800: caption, colour range, messages, recording.
cat > flat.json <<'JSON'
{ "mesh": {"nx": 32, "ny": 32, "nz": 5}, "perturbation": {"amplitude": 0.01},
  "load": {"lambda_x": 0.9, "lambda_y": 0.9} }
JSON
timeout 180 xvfb-run -a -s "-screen 0 1280x800x24" "$sulci" --scenario flat.json --script \
  "steps 60; view top; frames 3; report flat_report.json; screenshot flat.png; range percentile; \
   frames 3; screenshot flat_percentile.png; range physical; preset 99; lambda 0.95; frames 5; \
   report bad.json; record rec; frames 40; report recording.json; record off; frames 2; \
   report recorded.json; movie; caption off; frames 2; screenshot no_caption.png; quit" \
  > flat_log.txt 2>&1
rc=$?
check "the flat-layer window exits cleanly (rc $rc)" "[ $rc -eq 0 ]"
# A report's JSON on one line, and one of its arrays as "a,b,c".
flat_json() { tr -d '\n' < "$1" | sed 's/  */ /g'; }
array() { flat_json "$1" | sed -n "s/.*\"$2\": \[\([^]]*\)\].*/\1/p" | tr -d ' '; }
window=$(array flat_report.json window)
check "without --window-width the window fits the 1280 x 800 screen (got $window)" "[ \"$window\" = 1280,800 ]"
view=$(array flat_report.json view)
IFS=, read -r view_x _ view_w view_h <<< "${view:-0,0,0,0}"
panel=$(flat_json flat_report.json | sed -n 's/.*"panel_width": \([0-9.]*\).*/\1/p')
check "the 3-D view starts where the panel ends (view $view, panel $panel)" \
  "[ \"\$view_x\" -gt 0 ] && [ \"\$view_x\" = \"\${panel%.*}\" ] && [ \$((view_x + view_w)) -eq 1280 ] && [ \"\$view_h\" -eq 800 ]"
caption=$(flat_json flat_report.json | sed -n 's/.*"caption": "\([^"]*\)".*/\1/p')
check "the caption gives step, lambda, U/U_ref and the I and Y counts (\"$caption\")" \
  "echo \"\$caption\" | grep -Eq '^step [0-9]+ +lambda 0\.900 +U/U_ref [0-9.]+ +[0-9]+ I +[0-9]+ Y\$'"
# The caption's strip at the view's top-left: text on, plain background off.
strip="$((view_x + 15)) 15 $((view_x + 480)) 45"
on=$("$probe" flat.png $strip | awk '{print $2}')
off=$("$probe" no_caption.png $strip | awk '{print $2}')
check "the caption is drawn in the view (colour spread $on)" "[ \"\${on:-0}\" -gt 100 ]"
check "the caption switch turns it off (colour spread $off)" "[ \"\${off:-999}\" -lt 5 ]"
# The flat layer seen from the top, in the middle of the free part of the view.
box="$((view_x + 200)) 300 $((view_x + 400)) 500"
physical=$("$probe" flat.png $box | awk '{print $4}')
percentile=$("$probe" flat_percentile.png $box | awk '{print $4}')
check "the physical colour range shows a flat layer in one colour ($physical colours)" "[ \"\${physical:-99}\" -le 3 ]"
check "the percentile range blows its noise up ($percentile colours)" "[ \"\${percentile:-0}\" -ge 10 ]"
range=$(array flat_report.json color_range)
mark=$(flat_json flat_report.json | sed -n 's/.*"bar_mark": \([0-9.e-]*\).*/\1/p')
check "the stress range is 0 to 2 x the homogeneous stress, marked (range $range, mark $mark)" \
  "awk -v r=\"\$range\" -v m=\"\$mark\" 'BEGIN { split(r, a, \",\"); exit !(a[1] == 0 && m > 0.3 && m < 2 && a[2] > 1.999 * m && a[2] < 2.001 * m) }'"
check "the bad command's error is in the message area" \
  "flat_json bad.json | grep -q '\"error: no preset 99: there are [0-9]*, numbered 0 to [0-9]*\"' && flat_json bad.json | grep -q '\"errors\": 1'"
messages() { flat_json "$1" | sed -n 's/.*"messages": \[\([^]]*\)\].*/\1/p' | sed 's/", "/"\n"/g'; }
check "no message is shown twice" "[ -z \"\$(messages recorded.json | sort | uniq -d)\" ]"
frames=$(ls rec/frames 2>/dev/null | wc -l)
status=$(messages recording.json | grep -c 'frame')
check "recording ($frames frames) shows one status line, not a line per frame ($status lines)" \
  "[ \"\$frames\" -ge 3 ] && [ \"\$status\" -eq 1 ] && array recording.json status_lines | grep -q Recording"
check "the error stays until dismissed, the status line goes with the recording" \
  "flat_json recorded.json | grep -q 'no preset 99' && [ -z \"\$(array recorded.json status_lines)\" ]"
frame_size=$(od -An -tu1 -j16 -N8 rec/frames/frame_000000.png 2>/dev/null | tr -s ' ')
check "a recorded frame is the view without the panel ($frame_size)" \
  "[ \"\$frame_size\" = \" 0 0 \$((view_w / 256)) \$((view_w % 256)) 0 0 3 32\" ]"
check "a recorded frame carries the caption" \
  "[ \$(\"\$probe\" rec/frames/frame_000000.png 15 15 480 45 | awk '{print \$2}') -gt 100 ]"
if command -v ffmpeg > /dev/null; then
  check "the Make movie button encodes the recorded frames" "[ -s rec/movie.mp4 ]"
fi
# Without ffmpeg the button says what to install.
timeout 120 xvfb-run -a -s "-screen 0 1280x800x24" env PATH=/nonexistent "$sulci" --scenario flat.json \
  --script "record rec2; steps 20; frames 3; record off; movie; frames 10; report no_ffmpeg.json; quit" > movie_log.txt 2>&1
check "without ffmpeg the movie button says to install it" \
  "flat_json no_ffmpeg.json | grep -q 'needs ffmpeg, which is not installed: sudo apt-get install -y ffmpeg'"

# --- Presentation mode, and presets that show what they run with.
timeout 400 xvfb-run -a -s "-screen 0 1280x800x24" "$sulci" --presentation --font-scale 1.25 --script \
  "steps 200; screenshot presentation.png; report presentation.json; preset 1; frames 5; \
   report fig1.json; preset 2; frames 2; report square.json; preset 4; steps 300; report fig4.json; \
   preset 7; frames 10; steps 1500; report k2.json; quit" \
  > presentation_log.txt 2>&1
rc=$?
check "the presentation window exits cleanly (rc $rc)" "[ $rc -eq 0 ]"
number() { flat_json "$1" | sed -n "s/.*\"$2\": \([0-9.e-]*\).*/\1/p"; }
check "--presentation --font-scale 1.25 draws 30 px letters ($(number presentation.json font_size))" \
  "[ \"\$(number presentation.json font_size)\" = 30.0 ]"
check "the presentation panel is wider than the normal one ($(number presentation.json panel_width) > $panel)" \
  "awk -v a=\"\$(number presentation.json panel_width)\" -v b=\"$panel\" 'BEGIN { exit !(a > b) }'"
check "the Fig. 1 preset's panel shows its ramp: to 0.76 by 0.01" \
  "[ \"\$(number fig1.json target)\" = 0.76 ] && [ \"\$(number fig1.json increment)\" = 0.01 ]"
# Two frames in: the small molded layer can finish its whole protocol within a second.
check "during the square mold preset the pattern control says square" \
  "flat_json square.json | grep -q '\"mold_pattern\": \"square\"' && flat_json square.json | grep -q '\"protocol_running\": true'"
check "the plane-strain preset's caption gives lambda_x and lambda_y" \
  "flat_json fig4.json | grep -Eq '\"caption\": \"step [0-9]+ +lambda_x 0\.[0-9]+ +lambda_y 1\.000'"
# Fig. 5a's promise in the window itself (headless, every preset: preset_outcome_tests).
k2=$(flat_json k2.json | sed -n 's/.*"sulci": {\([^}]*\)}.*/\1/p')
junctions=$(echo "$k2" | sed -n 's/.*"junctions": \([0-9]*\).*/\1/p')
isolated=$(echo "$k2" | sed -n 's/.*"I": \([0-9]*\).*/\1/p')
check "the K = 2 mu preset joins its sulci into a network within 1500 steps ($k2)" \
  "[ \"\${junctions:-0}\" -ge 6 ] && [ \"\${isolated:-1}\" -eq 0 ]"

# --- The script keeps to what the controls allow, with the range in the error.
for bad in "lambda 0.05" "lambda 1.5" "lambdas 0.5 1.2" "cycle 0.2 0.7" "steps 2.5" "tile maybe" \
           "range auto" "field colour"; do
  "$sulci" --script "$bad" > refusal.txt 2>&1
  code=$?
  check "script \"$bad\" is refused with what is allowed (rc $code: $(head -c 120 refusal.txt))" \
    "[ $code -eq 2 ] && grep -Eq 'allowed|takes' refusal.txt"
done
"$sulci" --script "lambda 0.05" 2> refusal.txt
check "the lambda refusal names the slider's range" "grep -q 'allowed 0.3 to 1' refusal.txt"
"$sulci" --font-scale 9 2> refusal.txt
check "--font-scale outside 0.5 to 4 is refused" "grep -q 'allowed 0.5 to 4' refusal.txt"

[ $failed -eq 0 ] || cat log.txt flat_log.txt presentation_log.txt
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
