#!/usr/bin/env bash
# End-to-end checks of sulci run --from (a new run from a saved state's
# positions) and sulci refine (a state carried onto a finer lattice), in the
# style of cli_test.sh. Usage: refine_from_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"
# points FILE.vtu: the node positions of an exported state
points() { sed -n '/<Points>/,/<\/Points>/p' "$1"; }
# row N COLUMN FILE: a field of a CSV row (N = 1 is the first data row; "last" the last)
row() {
  if [ "$1" = last ]; then tail -1 "$3" | cut -d, -f"$2"; else sed -n "$(($1 + 1))p" "$3" | cut -d, -f"$2"; fi
}

# A small layer well past the Biot point: sulci within 3000 steps.
cat > src.json <<'JSON'
{ "mesh": {"nx": 24, "ny": 24, "nz": 7}, "load": {"lambda_x": 0.54, "lambda_y": 0.54},
  "perturbation": {"amplitude": 0.02}, "run": {"steps": 3000}, "output": {"every": 50} }
JSON
"$sulci" run src.json --out src --quiet
check "the source run sulcified (contacts in its last row)" test "$(row last 11 src/energy.csv)" -gt 0
"$sulci" export src/state.ckpt --vtu src.vtu --ascii 2>/dev/null

# --- sulci run --from ---------------------------------------------------
# (a) Another mesh is refused, naming both, before anything is written.
expect_error 2 '"rect" 24 x 24 x 7 nodes, a = 1' "$sulci" run src.json --from src/state.ckpt --out mism \
  --set mesh.nx=20
check "the refusal names the scenario's mesh too" grep -qF '"rect" 20 x 24 x 7 nodes, a = 1' err.txt
expect_error 2 "sides 2 x 0 h" "$sulci" run src.json --from src/state.ckpt --out mism --set mesh.side_x=2
expect_error 2 "\"hex\" 24 x 24 x 7" "$sulci" run src.json --from src/state.ckpt --out mism \
  --set mesh.kind=hex
check "a refused --from writes no folder" test ! -e mism
# A missing, corrupt or truncated state: the checkpoint's own message.
cp src/state.ckpt corrupt.ckpt
printf '\x55' | dd of=corrupt.ckpt bs=1 seek=5000 conv=notrunc status=none
head -c 3000 src/state.ckpt > truncated.ckpt
expect_error 2 "cannot open checkpoint" "$sulci" run src.json --from missing.ckpt --out bad_from
expect_error 2 "corrupt" "$sulci" run src.json --from corrupt.ckpt --out bad_from
expect_error 2 "truncated" "$sulci" run src.json --from truncated.ckpt --out bad_from
check "a refused --from state writes no folder" test ! -e bad_from
# resume has no --from: it continues a folder's own state.
expect_error 2 "--from" "$sulci" resume src --from src/state.ckpt

# (b) The new run starts at step 0 on the saved positions: its first row's
# energy is the saved state's, its step-0 checkpoint holds the same nodes.
"$sulci" run src.json --from src/state.ckpt --out start --set run.steps=0 2> start.log
check "--from says where it starts" grep -q "starting from the positions of src/state.ckpt (its step 3000" start.log
check "the first row is step 0 at time 0" test "$(row 1 1,2 start/energy.csv)" = "0,0"
check "the first row's energy is the saved state's" test "$(row 1 5 start/energy.csv)" = "$(row last 5 src/energy.csv)"
"$sulci" export start/state.ckpt --vtu start.vtu --ascii 2>/dev/null
check "the step-0 checkpoint holds the saved positions" cmp -s <(points src.vtu) <(points start.vtu)
check "from.txt names the saved state" grep -qx "$work/src/state.ckpt" <(head -1 start/from.txt)
# Another stretch: the first stage sets it on the saved positions (no reset).
"$sulci" run src.json --from src/state.ckpt --out stretched --quiet --set run.steps=0 \
  --set load.lambda_x=0.6 --set load.lambda_y=0.6
check "the first stage's stretch is the scenario's" test "$(row 1 3,4 stretched/energy.csv)" = "0.59999999999999998,0.59999999999999998"
"$sulci" export stretched/state.ckpt --vtu stretched.vtu --ascii 2>/dev/null
check "and the positions stay the saved ones" cmp -s <(points src.vtu) <(points stretched.vtu)

# (c) A --from run cut short and resumed (also from its step-0 checkpoint,
# as a run killed at once leaves it) ends as the uninterrupted one.
unload=(--set load.lambda_x=0.6 --set load.lambda_y=0.6)
"$sulci" run src.json --from src/state.ckpt --out whole --quiet --set run.steps=600 "${unload[@]}"
"$sulci" run src.json --from src/state.ckpt --out cut --quiet --set run.steps=250 "${unload[@]}"
"$sulci" resume cut --steps 600 --quiet
check "a --from run resumed writes the same energy.csv" cmp -s whole/energy.csv cut/energy.csv
check "and ends in the same state" cmp -s whole/state.ckpt cut/state.ckpt
"$sulci" run src.json --from src/state.ckpt --out at_zero --quiet --set run.steps=0 "${unload[@]}"
"$sulci" resume at_zero --steps 600 --quiet
check "a --from run resumed from step 0 keeps the saved positions" cmp -s whole/energy.csv at_zero/energy.csv
check "and ends in the same state as the uninterrupted one" cmp -s whole/state.ckpt at_zero/state.ckpt
# Interrupted by SIGINT mid-run, resumed, it ends as the uninterrupted one.
"$sulci" run src.json --from src/state.ckpt --out long_whole --quiet --set run.steps=12000 "${unload[@]}"
"$sulci" run src.json --from src/state.ckpt --out long --quiet --set run.steps=1000000 "${unload[@]}" &
pid=$!
for _ in $(seq 600); do [ -s long/state.ckpt ] && break; sleep 0.1; done
sleep 0.3
kill -INT $pid
wait $pid
rc=$?
check "SIGINT stops a --from run with 130 (got $rc)" test $rc -eq 130
stopped_at=$(row last 1 long/energy.csv)
check "it stopped before step 12000 (at $stopped_at)" test "$stopped_at" -lt 12000
"$sulci" resume long --quiet --steps 12000
check "a --from run interrupted and resumed writes the same energy.csv" cmp -s long_whole/energy.csv long/energy.csv
# --force without --from clears the old from.txt.
"$sulci" run src.json --out at_zero --force --quiet --set run.steps=0
check "--force removes a stale from.txt" test ! -e at_zero/from.txt

# (d) output.stage_states: each stage's end state kept for --from.
cat > ramp.json <<'JSON'
{ "mesh": {"nx": 24, "ny": 24, "nz": 7}, "load": {"lambda_x": 0.54, "lambda_y": 0.54},
  "dynamics": {"integrator": "newton"},
  "protocol": {"kind": "ramp", "target": 0.60, "increment": 0.02, "tolerance": 1e-6, "max_steps": 200},
  "run": {"steps": 100000}, "output": {"every": 1, "checkpoint_every": 3} }
JSON
"$sulci" run ramp.json --from src/state.ckpt --out kept --quiet --set output.stage_states=true
stages=$(($(wc -l < kept/protocol.csv) - 1))
check "one stage state per row of protocol.csv ($stages rows)" \
  test "$(ls kept/stages | grep -c '^stage_[0-9]\{6\}\.ckpt$')" -eq "$stages"
check "named by protocol.csv's stage column" test -f kept/stages/stage_000000.ckpt -a \
  -f "kept/stages/$(printf 'stage_%06d.ckpt' "$(row last 2 kept/protocol.csv)")"
# A run from stage 2's state at its stretch starts with that stage's energy.
lam=$(row 3 4 kept/protocol.csv)
"$sulci" run ramp.json --from kept/stages/stage_000002.ckpt --out from_stage --quiet --set run.steps=0 \
  --set "load.lambda_x=$lam" --set "load.lambda_y=$lam"
check "a run from a stage state starts with that stage's energy (1e-12)" awk -v a="$(row 3 8 kept/protocol.csv)" \
  -v b="$(row 1 5 from_stage/energy.csv)" 'BEGIN { d = (a - b) / a; exit !(d < 1e-12 && d > -1e-12) }'
"$sulci" run ramp.json --from src/state.ckpt --out unkept --quiet
check "without the key no stage state is kept" test ! -e unkept/stages
# Cut short and resumed, the run keeps the same stage states as the whole one.
"$sulci" run ramp.json --from src/state.ckpt --out kept_cut --quiet --set output.stage_states=true \
  --set run.steps=4
"$sulci" resume kept_cut --quiet --steps 100000
check "a resumed run keeps the same stage states" diff -r kept/stages kept_cut/stages
# --force clears them; a link in the folder's place stops resume.
"$sulci" run ramp.json --from src/state.ckpt --out kept_cut --quiet --force --set run.steps=0
check "--force removes the old stage states" test -z "$(ls kept_cut/stages 2>/dev/null)"
rm -rf kept_cut/stages && ln -s /tmp kept_cut/stages
expect_error 2 "stages is a symbolic link" "$sulci" resume kept_cut --steps 100000
expect_error 2 "is a symbolic link" "$sulci" run ramp.json --out kept_cut --force --quiet
check "a refused --force removes nothing" test -f kept_cut/energy.csv -a -f kept_cut/state.ckpt
rm kept_cut/stages && echo note > kept_cut/stages
expect_error 2 "stages is a regular file" "$sulci" resume kept_cut --steps 100000
expect_error 2 "is not a folder" "$sulci" run ramp.json --from src/state.ckpt --out kept_cut --force \
  --quiet --set output.stage_states=true
check "a file in the stages folder's place is kept" grep -qx note kept_cut/stages
# A start inside the folder --force clears is refused before anything goes.
expect_error 2 "lies in the output folder" "$sulci" run ramp.json --from kept/stages/stage_000001.ckpt \
  --out kept --force --quiet
check "and the state is kept" test -f kept/stages/stage_000001.ckpt

# --- sulci refine -------------------------------------------------------
for bad in 1 0 5 1.5 x -2 02; do
  expect_error 2 "allowed an integer from 2 to 4" "$sulci" refine src/state.ckpt --out bad.ckpt --factor "$bad"
done
expect_error 2 "cannot open checkpoint" "$sulci" refine missing.ckpt --out bad.ckpt
expect_error 2 "corrupt" "$sulci" refine corrupt.ckpt --out bad.ckpt
expect_error 2 "truncated" "$sulci" refine truncated.ckpt --out bad.ckpt
check "a refused refine writes nothing" test ! -e bad.ckpt
before=$(md5sum < src/state.ckpt)
expect_error 2 "is the input checkpoint" "$sulci" refine src/state.ckpt --out src/state.ckpt --force
expect_error 2 "is the input checkpoint" "$sulci" refine src/state.ckpt --out src/../src/state.ckpt
check "the input is kept" test "$before" = "$(md5sum < src/state.ckpt)"
expect_error 4 "is not a Sulci checkpoint" "$sulci" refine src/state.ckpt --out src/energy.csv --force
# Counts past the scenario's limits are named by key.
"$sulci" run src.json --out wide --quiet --set mesh.nx=2048 --set mesh.ny=4 --set mesh.nz=2 --set run.steps=0
expect_error 2 "mesh.nx = 6144 is invalid" "$sulci" refine wide/state.ckpt --out wide3.ckpt --factor 3

# The happy path: twice the nodes along each axis, the same box, on a
# gently perturbed layer.
cat > smooth.json <<'JSON'
{ "mesh": {"nx": 16, "ny": 16, "nz": 5}, "load": {"lambda_x": 0.7, "lambda_y": 0.7},
  "perturbation": {"amplitude": 0.05}, "run": {"steps": 300}, "output": {"every": 50} }
JSON
"$sulci" run smooth.json --out smooth --quiet
"$sulci" refine smooth/state.ckpt --out fine.ckpt 2> refine.log
check "refine reports the new lattice" grep -q "32 x 32 x 9 nodes, a = 0.5 (factor 2), step 0 at lambda = (0.7, 0.7)" refine.log
"$sulci" export fine.ckpt --vtu fine.vtu --ascii 2>/dev/null
check "the refined state has 8 times the elements" grep -q 'NumberOfCells="40960"' fine.vtu
check "and none inverted" awk '/Name="J"/ { on = 1; next } on && /<\/DataArray>/ { exit bad } on { for (i = 1; i <= NF; i++) if ($i <= 0) bad = 1 }' fine.vtu
expect_error 2 "already exists" "$sulci" refine smooth/state.ckpt --out fine.ckpt
check "refine --force replaces its own kind" "$sulci" refine smooth/state.ckpt --out fine.ckpt --force 2>/dev/null
# A run on the fine lattice from it; the coarse mesh is refused there.
sed 's/"nx": 16, "ny": 16, "nz": 5/"nx": 32, "ny": 32, "nz": 9, "a": 0.5/' smooth.json > fine.json
expect_error 2 "a = 0.5" "$sulci" run smooth.json --from fine.ckpt --out coarse_from
"$sulci" run fine.json --from fine.ckpt --out fine_run --quiet --set run.steps=20
check "a run from the refined state goes" grep -q finished fine_run/status.txt
check "its first row has no inverted element" test "$(row 1 9 fine_run/energy.csv)" = "0"
check "its first row's energy is the coarse state's (within 1e-3)" awk -F, -v c="$(row last 5 smooth/energy.csv)" \
  -v f="$(row 1 5 fine_run/energy.csv)" 'BEGIN { d = (f - c) / c; exit !(d < 1e-3 && d > -1e-3) }'
# The sulcified layer: factor 2 splits elements across the folded ones and
# turns some inside out (refused); factor 3 nests them and keeps the energy.
expect_error 2 "inverted elements" "$sulci" refine src/state.ckpt --out src2.ckpt
check "the refusal suggests factor 3" grep -q "try --factor 3" err.txt
check "a refused refinement writes nothing" test ! -e src2.ckpt
"$sulci" refine src/state.ckpt --out src3.ckpt --factor 3 2> refine3.log
# The mesh keys it prints are the refined mesh exactly.
keys=$(grep -o -- "--set mesh.nx=.* --out" refine3.log | sed 's/ --out$//')
check "refine prints the new mesh's keys" test "$keys" = "--set mesh.nx=72 --set mesh.ny=72 --set mesh.nz=19 --set mesh.a=0.33333333333333331"
# shellcheck disable=SC2086
"$sulci" run src.json --from src3.ckpt --out src3_run --quiet --set run.steps=0 $keys
check "the sulcified state refined by 3 keeps its energy (1e-9)" awk -F, -v c="$(row last 5 src/energy.csv)" \
  -v f="$(row 1 5 src3_run/energy.csv)" 'BEGIN { d = (f - c) / c; exit !(d < 1e-9 && d > -1e-9) }'
check "and its contacts" test "$(row 1 11 src3_run/energy.csv)" -gt 0
# A hex lattice, three times finer.
"$sulci" run src.json --out hex --quiet --set mesh.kind=hex --set mesh.nx=12 --set mesh.ny=8 --set mesh.nz=3 \
  --set run.steps=50
"$sulci" refine hex/state.ckpt --out hex3.ckpt --factor 3 2>/dev/null
"$sulci" export hex3.ckpt --vtu hex3.vtu --ascii 2>/dev/null
check "a hex state refined three times has 27 times the elements" grep -q 'NumberOfCells="31104"' hex3.vtu
"$sulci" refine --help > refine_help.txt
check "refine --help names the factors" grep -q "2, 3 or 4" refine_help.txt
"$sulci" run --help > run_help.txt
check "run --help documents --from" grep -q -- "--from STATE.ckpt" run_help.txt

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
