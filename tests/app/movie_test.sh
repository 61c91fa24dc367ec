#!/usr/bin/env bash
# sulci movie end to end: the frames of a short run are encoded with ffmpeg
# and the video is checked with ffprobe (frame count, width, height). Skipped
# (exit 77, ctest SKIP_RETURN_CODE) only where ffmpeg is not installed;
# ./setup.sh installs it. Usage: movie_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
if ! command -v ffmpeg >/dev/null || ! command -v ffprobe >/dev/null; then
  echo "movie_test: SKIPPED: ffmpeg/ffprobe not installed (sudo apt-get install -y ffmpeg)"
  exit 77
fi
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"

cat > small.json <<'JSON'
{ "mesh": {"nx": 12, "ny": 12, "nz": 4}, "load": {"lambda_x": 0.6, "lambda_y": 0.6},
  "perturbation": {"amplitude": 0.1}, "run": {"steps": 140}, "output": {"every": 20} }
JSON
# probe FILE: "frames,width,height" of its video stream, counted by decoding.
probe() {
  ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=nb_read_frames,width,height -of csv=p=0 "$1" |
    awk -F, '{ print $3 "," $1 "," $2 }'
}

# Frames 0, 20, ..., 140: eight frames of 160 x 120.
"$sulci" run small.json --out run --quiet --frames 20 --width 160 --height 120
check "the run drew eight frames" test -s run/frames/frame_000007.png -a ! -e run/frames/frame_000008.png
"$sulci" movie run --out movie.mp4 --fps 8 2>/dev/null
check "movie exits 0 and writes the video" test -s movie.mp4
got=$(probe movie.mp4)
check "the video holds the eight frames at 160 x 120 (ffprobe: $got)" test "$got" = "8,160,120"
check "at 8 frames per second: one second long" \
  test "$(ffprobe -v error -show_entries format=duration -of csv=p=0 movie.mp4 | cut -c1-3)" = "1.0"
# Odd sizes are padded to even ones (H.264 with yuv420p needs them).
"$sulci" run small.json --out odd --quiet --set run.steps=40 --frames 20 --width 161 --height 91
"$sulci" movie odd --out odd.mp4 2>/dev/null
got=$(probe odd.mp4)
check "odd frames are padded to 162 x 92 (ffprobe: $got)" test "$got" = "3,162,92"
# A second movie replaces the first; anything else is not overwritten.
"$sulci" movie odd --out movie.mp4 2>/dev/null
check "a video is replaced by a new one" test "$(probe movie.mp4)" = "3,162,92"
expect_error 4 "is not an MP4 video" "$sulci" movie run --out run/energy.csv

echo "movie_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
