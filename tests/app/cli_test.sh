#!/usr/bin/env bash
# End-to-end checks of the sulci command line: resume equals an uninterrupted
# run, interruption writes a final checkpoint, and bad input is refused with
# a message that names it. Usage: cli_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"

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
"$sulci" run small.json --out long_full --quiet --set run.steps=40000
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
"$sulci" resume long --quiet --steps 40000
check "interrupted then resumed equals uninterrupted" cmp -s long_full/energy.csv long/energy.csv

# A protocol run: a ramp writes protocol.csv with monotone lambda in the
# requested increments, and a run cut short then resumed mid-ramp ends
# with the same files as one run.
cat > ramp.json <<'JSON'
{ "mesh": {"nx": 8, "ny": 8, "nz": 4}, "load": {"lambda_x": 0.8, "lambda_y": 0.8},
  "perturbation": {"amplitude": 0.01},
  "protocol": {"kind": "ramp", "target": 0.7, "increment": 0.025, "tolerance": 1e-4, "max_steps": 150},
  "run": {"steps": 100000}, "output": {"every": 50} }
JSON
"$sulci" run ramp.json --out ramp_full --quiet
check "a ramp writes protocol.csv with a header and 5 stages" test "$(wc -l < ramp_full/protocol.csv)" -eq 6
check "ramp stages step lambda_x by the increment" awk -F, 'NR > 1 { want = 0.8 - 0.025 * (NR - 2); d = $4 - want; if (d > 1e-12 || d < -1e-12) bad = 1 } END { exit bad }' ramp_full/protocol.csv
last_step=$(tail -1 ramp_full/protocol.csv | cut -d, -f1)
"$sulci" run ramp.json --out ramp_part --quiet --set run.steps=$((last_step / 2))
"$sulci" resume ramp_part --quiet --steps 100000
check "a ramp resumed mid-way writes the same protocol.csv" cmp -s ramp_full/protocol.csv ramp_part/protocol.csv
check "a ramp resumed mid-way ends in the same state" cmp -s ramp_full/state.ckpt ramp_part/state.ckpt
check "a ramp resumed mid-way writes the same energy.csv" cmp -s ramp_full/energy.csv ramp_part/energy.csv
expect_error 2 "the ramp goes nowhere" "$sulci" run ramp.json --out bad_ramp --set protocol.target=0.8
expect_error 2 "protocol.turn < load.lambda_x" "$sulci" run ramp.json --out bad_cycle --set protocol.kind=cycle \
  --set protocol.turn=0.9
expect_error 2 "needs a mold" "$sulci" run ramp.json --out bad_mold --set protocol.kind=mold

# VTU export of a saved state; bad input named.
"$sulci" export ramp_full/state.ckpt --vtu state.vtu 2>/dev/null
check "export writes a VTU grid with one cell per tetrahedron" grep -q 'NumberOfCells="960"' state.vtu
printf 'junk' > junk.ckpt
expect_error 2 "not a Sulci checkpoint" "$sulci" export junk.ckpt --vtu x.vtu
expect_error 4 "cannot" "$sulci" export ramp_full/state.ckpt --vtu /nonexistent-dir/x.vtu

# Analysis of a saved state: every file, numbers in them.
"$sulci" analyse full/state.ckpt --out analysed 2>/dev/null
check "analyse writes its six files" test -s analysed/analysis.json -a -s analysed/profile.csv -a -s analysed/energy_map.csv \
  -a -s analysed/energy_map.png -a -s analysed/energy_depth.csv -a -s analysed/skeleton.png
check "analysis.json holds the junctions' kinds and the Y's bond order" grep -q '"Y_psi6"' analysed/analysis.json
check "the energy map has one row per column cell" test "$(wc -l < analysed/energy_map.csv)" -eq 257
check "the depth profile has one row per element layer" test "$(wc -l < analysed/energy_depth.csv)" -eq 5
check "analysis.json holds the spacing" grep -q '"spacing_over_h"' analysed/analysis.json
check "analysis.json holds the anisotropy" grep -q '"anisotropy"' analysed/analysis.json
expect_error 2 "--map-scale = 0 is invalid" "$sulci" analyse full/state.ckpt --out analysed2 --map-scale 0
expect_error 2 "already holds files" "$sulci" analyse full/state.ckpt --out analysed

# The flat layer's Biot point: a bracket that holds the sign change, and bad input named.
"$sulci" stability small.json --tolerance 1e-3 > stability.json 2>/dev/null
stable=$(sed -n 's/.*"stable_lambda_x": \([0-9.]*\).*/\1/p' stability.json)
unstable=$(sed -n 's/.*"unstable_lambda_x": \([0-9.]*\).*/\1/p' stability.json)
check "stability brackets the 16 x 16 x 5 layer's Biot point ($unstable to $stable) within 1e-3, below the continuum 0.666" \
  awk -v s="$stable" -v u="$unstable" 'BEGIN { exit !(u < s && s - u <= 1e-3 && u > 0.45 && s < 0.666) }'
expect_error 2 "--ratio = 2 is invalid: allowed 0 (plane strain) to 1" "$sulci" stability small.json --ratio 2
expect_error 2 "--tolerance = nan is invalid: allowed 1e-7 to 0.1" "$sulci" stability small.json --tolerance nan
expect_error 2 "rectangular mesh only" "$sulci" stability small.json --set mesh.kind=hex --set mesh.nx=18
expect_error 2 "allowed MX,MY" "$sulci" stability small.json --wave 1
expect_error 2 "allowed 0 to 7 along x" "$sulci" stability small.json --wave 8,0

# A side scan runs each cell and names the lowest.
"$sulci" scan ramp.json --sides 1.5,2,2.5 --out scan --set protocol.kind=relax --set protocol.max_steps=20 \
  2> scan.log || true
check "a scan writes one row per side" test "$(wc -l < scan/scan.csv)" -eq 4
check "a scan names its lowest side" grep -q "lowest energy" scan.log
expect_error 2 "--sides" "$sulci" scan ramp.json --sides 2,x --out bad_scan
expect_error 2 "from:to:step" "$sulci" scan ramp.json --sides 3:2:0.5 --out bad_scan2
# With --fixed-spacing the node counts follow the side: h = 3 a, so 1.5 h and
# 2.5 h are 4.5 a and 7.5 a, rounded to even counts.
"$sulci" scan ramp.json --sides 1.5,2.5 --fixed-spacing --out scan_fixed --set protocol.kind=relax \
  --set protocol.max_steps=5 2> /dev/null || true
check "a fixed-spacing scan grows the cell's node counts with the side" \
  test "$(cut -d, -f13,14 scan_fixed/scan.csv | tr '\n' ' ')" = "nx,ny 4,4 8,8 "
# A mold released by Newton, stopped 10 iterations into the release and
# resumed, ends as the run that went straight through.
cat > mold_newton.json <<'JSON'
{ "mesh": {"nx": 16, "ny": 16, "nz": 5}, "load": {"lambda_x": 0.5, "lambda_y": 0.5},
  "perturbation": {"amplitude": 0.0}, "mold": {"pattern": "square"},
  "protocol": {"kind": "mold", "mold_steps": 300, "tolerance": 1e-9, "max_steps": 100,
               "release_integrator": "newton"}, "run": {"steps": 100000} }
JSON
"$sulci" run mold_newton.json --out mold_full --quiet
"$sulci" run mold_newton.json --out mold_part --quiet --set run.steps=310
"$sulci" resume mold_part --steps 100000 --quiet
check "a Newton release relaxes to its tolerance ($(tail -1 mold_full/protocol.csv | cut -d, -f10))" \
  test "$(tail -1 mold_full/protocol.csv | cut -d, -f3,17)" = "release,1"
check "a Newton release stopped part way resumes to the same end" \
  cmp -s mold_full/protocol.csv mold_part/protocol.csv
expect_error 2 'protocol.release_integrator = "verlet" is invalid: allowed: one of "same" "damped" "fire" "newton"' \
  "$sulci" run ramp.json --out bad_release --set protocol.release_integrator=verlet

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

# Every stop signal ends a run with a final checkpoint and exit code
# 128 + N; SIGKILL (no handler) leaves the last periodic checkpoint. Each
# interrupted run, resumed, ends with the uninterrupted run's files.
"$sulci" run small.json --out sig_full --quiet --set run.steps=20000 --set output.checkpoint_every=200
for sig in TERM:143 HUP:129 QUIT:131 KILL:137; do
  name=${sig%%:*}
  want=${sig##*:}
  rm -rf "sig_$name"
  "$sulci" run small.json --out "sig_$name" --quiet --set run.steps=20000 \
    --set output.checkpoint_every=200 &
  pid=$!
  for _ in $(seq 600); do [ -s "sig_$name/state.ckpt" ] && break; sleep 0.05; done
  sleep 0.3
  kill -"$name" $pid
  wait $pid
  rc=$?
  check "SIG$name exits with $want (got $rc)" test $rc -eq "$want"
  check "SIG$name leaves a loadable checkpoint" "$sulci" render "sig_$name/state.ckpt" --out "sig_$name.png" --width 32 --height 24
  "$sulci" resume "sig_$name" --quiet
  check "after SIG$name the resumed energy.csv equals the uninterrupted one" cmp -s sig_full/energy.csv "sig_$name/energy.csv"
  check "after SIG$name the resumed checkpoint equals the uninterrupted one" cmp -s sig_full/state.ckpt "sig_$name/state.ckpt"
done

# Rollbacks write no row twice: the steps of energy.csv only go up.
"$sulci" run small.json --out rolled --quiet --set dynamics.dt_factor=10 --set run.steps=400 --set output.every=10
check "a run with rollbacks repeats no energy.csv row" \
  awk -F, 'NR > 2 && $1 <= prev { bad = 1 } NR > 1 { prev = $1 } END { exit bad }' rolled/energy.csv
check "the run did roll back" awk -F, 'NR > 1 { r = $13 } END { exit !(r > 0) }' rolled/energy.csv

# The command line's own errors use the documented exit code 2.
expect_error 2 "--bogus" "$sulci" run small.json --out x --bogus
expect_error 2 "required" "$sulci" run
"$sulci" --help > help.txt
check "--help lists the exit codes" grep -q "Exit codes: 0 done; 1 sulci collect" help.txt

# A resumed run goes on drawing frames as the run did: the same numbers,
# the same camera, the same bytes as an uninterrupted run's frames.
"$sulci" run small.json --out frames_full --quiet --set run.steps=300 --frames 50 --width 96 --height 64 --view top
"$sulci" run small.json --out frames_part --quiet --set run.steps=120 --frames 50 --width 96 --height 64 --view top
"$sulci" resume frames_part --steps 300 --quiet
check "a resumed run writes the same frames" diff -r frames_full/frames frames_part/frames
"$sulci" run small.json --out frames_none --quiet --set run.steps=100
"$sulci" resume frames_none --steps 200 --frames 100 --quiet
check "resume --frames draws frames for a run that had none" test -s frames_none/frames/frame_000002.png

# The memory estimate a run is checked against lies within 20 % of the
# peak resident memory the run then reports (128 x 128 x 17, contact on).
"$sulci" run small.json --out mem --set mesh.nx=128 --set mesh.ny=128 --set mesh.nz=17 \
  --set run.steps=40 --threads 2 2> mem.err
est=$(grep -o 'about [0-9]* MB' mem.err | grep -o '[0-9]*')
peak=$(grep -o 'peak memory [0-9]* MB' mem.err | grep -o '[0-9]*')
check "the memory estimate ($est MB) is within 20 % of the peak resident memory ($peak MB)" \
  awk -v e="$est" -v m="$peak" 'BEGIN { r = e / m; exit !(r > 0.8 && r < 1.2) }'

expect_error 2 "twice" "$sulci" scan small.json --sides 2,2.5,2 --out scan_twice

# Special files given as outputs are refused and left in place.
mkfifo out.fifo
ln -s frame.png out.link
expect_error 4 "a FIFO" "$sulci" render full/state.ckpt --out out.fifo --width 32 --height 24
expect_error 4 "a symbolic link" "$sulci" export full/state.ckpt --vtu out.link
check "the FIFO is still a FIFO" test -p out.fifo
check "the link is still a link" test -L out.link
# The largest side the help allows does render.
"$sulci" render full/state.ckpt --out wide.png --width 16384 --height 2 > /dev/null 2>&1
check "a 16384 px wide frame renders" test "$(head -c 4 wide.png | tail -c 3)" = "PNG"

# --force removes exactly what a run writes: no table or frame of the older
# run stays, and a file of the user's is kept.
"$sulci" run ramp.json --out forced --quiet --frames 50 --width 32 --height 24 --set run.steps=200
echo "mine" > forced/notes.txt
touch forced/state.ckpt.tmp.12345
"$sulci" run small.json --out forced --force --quiet --set run.steps=100
check "--force removes the older protocol.csv" test ! -e forced/protocol.csv
check "--force removes the older frames" test -z "$(ls forced/frames 2>/dev/null)"
check "--force removes a stale temporary" test ! -e forced/state.ckpt.tmp.12345
check "--force keeps the user's own file" grep -q mine forced/notes.txt
check "--force writes the new run" test -s forced/state.ckpt

# resume checks the folder as a whole: spliced, cut, reordered, edited or
# emptied files are refused with what disagrees, and nothing is written.
splice() {  # splice NAME: a copy of the finished small run to damage
  rm -rf "$1" && cp -r full "$1"
}
splice other && cp ramp_full/state.ckpt other/state.ckpt
expect_error 2 "different runs" "$sulci" resume other --steps 900
splice cut && head -c -7 full/energy.csv > cut/energy.csv
expect_error 2 "cut short" "$sulci" resume cut --steps 900
splice reordered && { head -1 full/energy.csv; tail -n +2 full/energy.csv | sort -t, -k1,1nr; } > reordered/energy.csv
expect_error 2 "out of order" "$sulci" resume reordered --steps 900
splice garbage && sed -i '4s/.*/garbage,rows,here/' garbage/energy.csv
expect_error 2 "line 4" "$sulci" resume garbage --steps 900
splice edited && sed -i '5s/,[^,]*$/,nan/' edited/energy.csv
expect_error 2 "not a finite number" "$sulci" resume edited --steps 900
splice header && head -1 full/energy.csv > header/energy.csv
expect_error 2 "does not match state.ckpt" "$sulci" resume header --steps 900
check "a refused resume leaves the folder as it was" cmp -s full/energy.csv other/energy.csv
# Rows that still parse, but are not the run's own: the checkpoint's digest
# of its tables finds an edited digit and a deleted middle row.
splice digit && sed -i '3s/,0\.\([0-9]\)/,0.\19/' digit/energy.csv
check "the digit edit changed the file" sh -c '! cmp -s full/energy.csv digit/energy.csv'
expect_error 2 "were edited or replaced" "$sulci" resume digit --steps 900
splice middle && sed -i '5d' middle/energy.csv
expect_error 2 "energy.csv holds 12 rows" "$sulci" resume middle --steps 900
# ... and so does the frame ledger: a frame deleted, replaced by another,
# frames.json edited or deleted, and a --frames that would renumber them.
frames_splice() { rm -rf "$1" && cp -r frames_full "$1"; }
frames_splice frame_gone && rm frame_gone/frames/frame_000002.png
expect_error 2 "frames holds 6 frames" "$sulci" resume frame_gone --steps 400
frames_splice frame_swapped && cp frame_swapped/frames/frame_000000.png frame_swapped/frames/frame_000003.png
expect_error 2 "frames differs" "$sulci" resume frame_swapped --steps 400
frames_splice record_edited && sed -i 's/96/97/' record_edited/frames/frames.json
expect_error 2 "frames differs" "$sulci" resume record_edited --steps 400
frames_splice record_gone && rm record_gone/frames/frames.json
expect_error 2 "frames.json is missing" "$sulci" resume record_gone --steps 400
frames_splice renumber
expect_error 2 "allowed: 50, or 0" "$sulci" resume renumber --steps 400 --frames 20

# Cases from a hostile review: each refused with the key and the range.
expect_error 2 "mesh.a" "$sulci" run small.json --out tiny_a --set mesh.a=5e-324
echo '{"": {}, "run": {"steps": 10}}' > empty_section.json
expect_error 2 "unknown section" "$sulci" run empty_section.json --out empty_section
expect_error 2 "perturbation.seed" "$sulci" run small.json --out seed --set perturbation.seed=9007199254740993
expect_error 2 "twice" "$sulci" run small.json --out twice --set mesh.nx=18 --set mesh.nx=20
expect_error 2 "below the step" "$sulci" resume full --steps 100
expect_error 2 "must be >= 0" "$sulci" resume full --steps -5
splice fifo && rm fifo/state.ckpt && mkfifo fifo/state.ckpt
expect_error 2 "is a special file" timeout 20 "$sulci" resume fifo
echo '{"vary": {"material.K": [5, 6], "material.K,material.mu": [2, 3]}}' > twice_spec.json
expect_error 2 "varied twice" "$sulci" sweep twice_spec.json --out twice_sweep

# Values of the key's own type in a sweep spec, paths fit for jobs.txt,
# and "not given" never a value a user may give.
echo '{"set": {"run.steps": "60"}, "vary": {"material.K": [5, 6]}}' > string_int.json
expect_error 2 'run.steps = "60" is invalid: not an integer' "$sulci" sweep string_int.json --out string_int
echo '{"vary": {"material.K": [5, 6]}}' > spec_ok.json
expect_error 2 "control character" "$sulci" sweep spec_ok.json --out "$(printf 'line\nbreak')"
check "a refused sweep --out creates no folder" test ! -e "$(printf 'line\nbreak')"
expect_error 2 "must be >= 0" "$sulci" resume full --frames -1
expect_error 2 "--profile-y = nan is invalid" "$sulci" analyse full/state.ckpt --out prof --profile-y nan
expect_error 2 "or 0 for all cores" "$sulci" run small.json --out th --threads -3

# From the second hostile review. A command replaces only files of the
# kind it writes: not its own input, not a run's tables, not a sweep's files.
expect_error 4 "is not a PNG image" "$sulci" render full/state.ckpt --out full/state.ckpt --width 32 --height 24
expect_error 4 "is not a VTK file" "$sulci" export full/state.ckpt --vtu full/energy.csv
check "the checkpoint and the table are kept" cmp -s full/energy.csv other/energy.csv
"$sulci" sweep spec_ok.json --out own_sweep 2>/dev/null
expect_error 2 "the sweep's own sweep.csv" "$sulci" collect own_sweep --out own_sweep/sweep.csv
expect_error 2 "among its results" "$sulci" collect own_sweep --out own_sweep/jobs/job_0001/out/energy.csv
# A job's results are its own: another job's copied in are not collected.
"$sulci" run own_sweep/jobs/job_0001/scenario.json --out own_sweep/jobs/job_0001/out --quiet --set run.steps=20 2>/dev/null
"$sulci" run own_sweep/jobs/job_0002/scenario.json --out own_sweep/jobs/job_0002/out --quiet --set run.steps=20 2>/dev/null
rm -rf own_sweep/jobs/job_0002/out && cp -r own_sweep/jobs/job_0001/out own_sweep/jobs/job_0002/out
"$sulci" collect own_sweep --out own.csv 2>err.txt
check "a job holding another's results is marked mismatched" grep -q "^job_0002,6,mismatched" own.csv
# A run's files that are links are refused before any step is taken.
splice linked && mv linked/energy.csv linked_energy.csv && ln -s ../linked_energy.csv linked/energy.csv
expect_error 2 "is a symbolic link" "$sulci" resume linked --steps 900
# A run whose output pipe closes stops with a checkpoint and exit code 141.
rm -rf piped
{ "$sulci" run small.json --out piped --set run.steps=200000 2>&1; echo "rc=$?" > piped_rc.txt; } | head -c 1 > /dev/null
check "a closed output pipe ends the run with 141" grep -q "rc=141" piped_rc.txt
check "and a checkpoint" test -s piped/state.ckpt
# A run keeps its starting state at once: killed before any periodic
# checkpoint, it resumes to the uninterrupted run's files.
"$sulci" run small.json --out early --quiet --set output.checkpoint_every=0 --set output.checkpoint_seconds=0 &
early=$!
# Killed as soon as the starting checkpoint is there (a loaded machine may
# take seconds to get that far; without it the check below fails).
for _ in $(seq 300); do [ -s early/state.ckpt ] && break; sleep 0.1; done
kill -KILL $early 2>/dev/null
wait $early 2>/dev/null
check "a run killed before its first periodic checkpoint has a checkpoint" test -s early/state.ckpt
"$sulci" resume early --quiet 2>/dev/null
"$sulci" run small.json --out early_full --quiet --set output.checkpoint_every=0 --set output.checkpoint_seconds=0
check "and resumes to the uninterrupted run's energy.csv" cmp -s early_full/energy.csv early/energy.csv
# Ambiguous sweeps, dropped scan sides, numbers out of any sense.
echo '{"set": {"material.K": 5}, "vary": {"material.K": [2, 3]}}' > set_and_vary.json
expect_error 2 "both in \"set\" and varied" "$sulci" sweep set_and_vary.json --out set_and_vary
echo '{"vary": {"material.K,material.K": [2, 3]}}' > named_twice.json
expect_error 2 "named twice" "$sulci" sweep named_twice.json --out named_twice
echo '{"vary": {"protocol.kind": ["steps", "cycle"], "protocol.turn": [0.9]}}' > bad_job.json
expect_error 2 "job_0002" "$sulci" sweep bad_job.json --out bad_job
expect_error 2 "mesh.side_x = 5 is not used by a scan" "$sulci" scan small.json --sides 2,3 --set mesh.side_x=5 --out scan_side
expect_error 2 "allowed 0 (none) to 1e12" "$sulci" run small.json --out big_frames --frames 99999999999999999999
expect_error 2 "makes over 1e15 stages" "$sulci" run ramp.json --out tiny_increment --set protocol.increment=1e-300
expect_error 2 "load.lambda_x = 1e-09 is invalid" "$sulci" run small.json --out tiny_lambda --set load.lambda_x=1e-9
expect_error 2 "spacings of 0.2 a to 5 a" "$sulci" run small.json --out tiny_side --set mesh.side_x=1e-300
expect_error 2 "not true or false" "$sulci" run small.json --out yes --set contact.enabled=yes
"$sulci" run small.json --out integral --quiet --set mesh.nx=16.0 --set run.steps=1e1
check "an integral float is the integer it names" grep -q '"nx": 16' integral/scenario.json

# From the third hostile review.
# A refused resume changes nothing, scenario.json included.
frames_splice refused_frames && cp refused_frames/scenario.json refused_scenario.json
expect_error 2 "allowed: 50, or 0" "$sulci" resume refused_frames --steps 35000 --frames 7
check "a refused resume leaves scenario.json as it was" cmp -s refused_scenario.json refused_frames/scenario.json
# One process per output folder.
rm -rf locked
"$sulci" run small.json --out locked --quiet --set run.steps=1000000 &
holder=$!
for _ in $(seq 100); do [ -s locked/state.ckpt ] && break; sleep 0.05; done
expect_error 2 "being written by another sulci process" "$sulci" run small.json --out locked --force --quiet
expect_error 2 "being written by another sulci process" "$sulci" resume locked --quiet
kill -TERM $holder 2>/dev/null
wait $holder 2>/dev/null
# A signal ignored at start (nohup) stays ignored.
nohup "$sulci" run small.json --out nohupped --quiet --set run.steps=30000 > /dev/null 2>&1 &
ignored=$!
sleep 0.5
kill -HUP $ignored 2>/dev/null
wait $ignored
check "SIGHUP under nohup is ignored (the run finishes)" grep -q finished nohupped/status.txt
# --force never reaches through a frames link.
mkdir -p outside && touch outside/frame_000001.png && mkdir -p linked_frames && touch linked_frames/energy.csv
ln -s ../outside linked_frames/frames
expect_error 2 "frames\" is a symbolic link" "$sulci" run small.json --out linked_frames --force --frames 100
check "the linked folder's files are kept" test -e outside/frame_000001.png
# Numbers mean what they read as; the environment is bounded like --threads.
expect_error 2 "leading zero" "$sulci" run small.json --out octal --frames 0100
expect_error 2 "not a decimal integer" "$sulci" render full/state.ckpt --out hex.png --width 0x10 --height 10
expect_error 2 "OMP_NUM_THREADS" env OMP_NUM_THREADS=100000 "$sulci" run small.json --out omp
expect_error 2 "--profile-y = -1 is invalid" "$sulci" analyse full/state.ckpt --out prof_neg --profile-y -1
echo '{"vary": {"material.K": [2, 2.0]}}' > same_value.json
expect_error 2 "twice" "$sulci" sweep same_value.json --out same_value
# Results that cannot be tied to their job are not collected.
rm own_sweep/jobs/job_0002/out/scenario.json
"$sulci" collect own_sweep --out own2.csv 2>/dev/null
check "results without their scenario are marked mismatched" grep -q "^job_0002,6,mismatched" own2.csv
# A movie goes only to a new path or over an earlier video.
expect_error 4 "is not an MP4 video" "$sulci" movie frames_full --out frames_full/state.ckpt

# The window's script accepts what its controls allow, and says the range
# before any window opens.
expect_error 2 "lambda 0.05 is out of range: allowed 0.3 to 1" "$sulci" --script "lambda 0.05"
expect_error 2 "steps -5 is out of range" "$sulci" --script "steps -5"
expect_error 2 "ramp increment 0 is out of range" "$sulci" --script "ramp 0.7 0"

# A Newton relax ends relaxed, and its row's residual is within the tolerance.
"$sulci" run ramp.json --set protocol.kind=relax --set dynamics.integrator=newton \
  --set protocol.tolerance=1e-9 --set load.lambda_x=0.8 --set load.lambda_y=0.8 \
  --set perturbation.amplitude=0.2 --out newton_relax >/dev/null 2>&1
check "a Newton relax stage ends relaxed" awk -F, 'NR == 2 { ok = $17 == 1 && $10 <= 1e-9 } END { exit !ok }' newton_relax/protocol.csv
check "a Newton relax takes a few iterations" awk -F, 'NR == 2 { ok = $16 <= 12 } END { exit !ok }' newton_relax/protocol.csv
expect_error 2 "dynamics.integrator" "$sulci" run ramp.json --set dynamics.integrator=gauss --out bad_integrator

# A name of 251 bytes (with .png, 255: the longest a folder holds) is written.
long_name=$(printf 'n%.0s' $(seq 251)).png
"$sulci" render full/state.ckpt --out "$long_name" --width 16 --height 16 2>/dev/null
check "a 255-byte file name is written" test -s "$long_name"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
