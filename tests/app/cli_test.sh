#!/usr/bin/env bash
# End-to-end checks of the sulci command line: resume equals an uninterrupted
# run, interruption writes a final checkpoint, and bad input is refused with
# a message that names it. Usage: cli_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
check() {  # check DESCRIPTION COMMAND...
  local what=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $what"; fi
}
# expect_error CODE WORD COMMAND...: exits with CODE and stderr names WORD
expect_error() {
  local code=$1 word=$2
  shift 2
  "$@" 2>err.txt >/dev/null
  local rc=$?
  if [ $rc -eq "$code" ] && grep -qF -- "$word" err.txt; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: '$*' exited $rc (want $code) with: $(cat err.txt) (want '$word')"
  fi
}

cat > small.json <<'JSON'
{ "mesh": {"nx": 16, "ny": 16, "nz": 5}, "load": {"lambda_x": 0.7, "lambda_y": 0.7},
  "perturbation": {"amplitude": 0.05}, "run": {"steps": 600}, "output": {"every": 50} }
JSON

# Resume from a shorter run gives the same energy.csv and state as one run.
"$sulci" run small.json --out full --quiet
"$sulci" run small.json --out part --quiet --set run.steps=250
"$sulci" resume part --steps 600 --quiet
check "resumed energy.csv equals the uninterrupted one" cmp -s full/energy.csv part/energy.csv
check "resumed checkpoint equals the uninterrupted one" cmp -s full/state.ckpt part/state.ckpt

# SIGINT writes a final checkpoint; resuming it reproduces the uninterrupted run.
"$sulci" run small.json --out long_full --quiet --set run.steps=4000
"$sulci" run small.json --out long --quiet --set run.steps=1000000 --frames 100000000 --width 64 --height 48 &
pid=$!
# The first frame is written once the run is under way (and handles signals).
for _ in $(seq 600); do [ -s long/frames/frame_000000.png ] && break; sleep 0.1; done
sleep 0.5
kill -INT $pid
wait $pid
rc=$?
check "SIGINT exits with 130 (got $rc)" test $rc -eq 130
check "SIGINT leaves a checkpoint" test -s long/state.ckpt
"$sulci" resume long --quiet --steps 4000
check "interrupted then resumed equals uninterrupted" cmp -s long_full/energy.csv long/energy.csv

# Bad input: named, with the allowed range, nothing written over.
expect_error 2 "unknown key \"mesh.nq\"" "$sulci" run small.json --out bad1 --set mesh.nq=3
expect_error 2 "load.lambda_x = 0 is invalid" "$sulci" run small.json --out bad2 --set load.lambda_x=0
expect_error 2 "material.K = -1 is invalid" "$sulci" run small.json --out bad3 --set material.K=-1
expect_error 2 "not a finite number" "$sulci" run small.json --out bad4 --set load.lambda_y=nan
expect_error 2 "mesh.nx = 15 is invalid" "$sulci" run small.json --out bad5 --set mesh.nx=15
expect_error 2 "cannot open scenario file" "$sulci" run missing.json --out bad6
expect_error 2 "--threads = -3 is invalid" "$sulci" run small.json --out bad7 --threads -3
expect_error 2 "needs about" "$sulci" run small.json --out bad8 --set mesh.nx=4000 --set mesh.ny=4000 \
  --set mesh.nz=12
check "refused runs leave no folders" test ! -e bad1 -a ! -e bad2 -a ! -e bad8
before=$(md5sum full/energy.csv)
expect_error 2 "already holds files" "$sulci" run small.json --out full
check "an existing output folder is not touched" test "$before" = "$(md5sum full/energy.csv)"

# Corrupt and truncated checkpoints are refused by every command that reads them.
cp full/state.ckpt corrupt.ckpt
printf '\x55' | dd of=corrupt.ckpt bs=1 seek=5000 conv=notrunc status=none
head -c 3000 full/state.ckpt > truncated.ckpt
expect_error 2 "corrupt" "$sulci" render corrupt.ckpt --out x.png
expect_error 2 "truncated" "$sulci" render truncated.ckpt --out x.png
mkdir -p broken && cp full/energy.csv broken/ && cp corrupt.ckpt broken/state.ckpt
expect_error 2 "corrupt" "$sulci" resume broken

# An output that cannot be written is reported, the run goes on, the rest is kept.
mkdir -p blocked/energy.csv
expect_error 4 "cannot write" "$sulci" run small.json --out blocked --force --quiet --set run.steps=100
check "the checkpoint is written though energy.csv is not" test -s blocked/state.ckpt

# Rendering options and the movie command.
"$sulci" render full/state.ckpt --out frame.png --width 200 --height 150 2>/dev/null
check "render writes a PNG" test "$(head -c 4 frame.png | tail -c 3)" = "PNG"
expect_error 2 "--view = \"side\" is invalid" "$sulci" render full/state.ckpt --out y.png --view side
expect_error 2 "--range = \"3:1\" is invalid" "$sulci" render full/state.ckpt --out y.png --range 3:1
expect_error 2 "--width/--height = 0 x 150" "$sulci" render full/state.ckpt --out y.png --width 0 --height 150
expect_error 2 "frame_000000.png not found" "$sulci" movie full --out m.mp4
"$sulci" run small.json --out framed --quiet --set run.steps=100 --frames 50 --width 160 --height 120
check "frames 0, 50 and 100 are written" test -s framed/frames/frame_000002.png -a ! -e framed/frames/frame_000003.png
if command -v ffmpeg >/dev/null; then
  "$sulci" movie framed --out m.mp4 2>/dev/null
  check "movie encodes the frames" test -s m.mp4
else
  expect_error 2 "apt-get install -y ffmpeg" "$sulci" movie framed --out m.mp4
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
