#!/usr/bin/env bash
# A sweep end to end: expand a K x lambda spec, run the job list with GNU
# parallel, merge the results with sulci collect, and check what comes out.
set -euo pipefail
SULCI=$1
command -v parallel >/dev/null || { echo "GNU parallel is missing: sudo apt-get install -y parallel" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$work/base.json" <<'JSON'
{"mesh": {"nx": 8, "ny": 8, "nz": 4}, "run": {"steps": 40}, "output": {"every": 20}}
JSON
cat > "$work/spec.json" <<'JSON'
{"base": "base.json", "set": {"perturbation.seed": 3},
 "vary": {"material.K": [2, 30], "load.lambda_x,load.lambda_y": [0.6, 0.8]}}
JSON
"$SULCI" sweep "$work/spec.json" --out "$work/sweep" 2> "$work/sweep.log" || fail "sweep: $(cat "$work/sweep.log")"
[ "$(wc -l < "$work/sweep/jobs.txt")" = 4 ] || fail "expected 4 jobs"
grep -q "array=1-4" "$work/sweep/slurm.sbatch" || fail "slurm array size"
grep -q '"K": 2' "$work/sweep/jobs/job_0001/scenario.json" || fail "job 1 has K = 2"
grep -q '"lambda_y": 0.8' "$work/sweep/jobs/job_0004/scenario.json" || fail "job 4 has lambda_y = 0.8"

# Collect before running: every job missing, exit 1, the table still written.
set +e
"$SULCI" collect "$work/sweep" --out "$work/early.csv" 2>/dev/null
rc=$?
set -e
[ $rc = 1 ] || fail "collect with no results should exit 1 (got $rc)"
[ "$(grep -c ',missing$' "$work/early.csv")" = 4 ] || fail "4 missing rows"

parallel -j 2 < "$work/sweep/jobs.txt" || fail "a job failed"
SULCI="$SULCI" "$SULCI" collect "$work/sweep" --out "$work/results.csv" 2> "$work/collect.log" ||
  fail "collect: $(cat "$work/collect.log")"
[ "$(wc -l < "$work/results.csv")" = 5 ] || fail "header + 4 rows"
head -1 "$work/results.csv" | grep -q "^job,material.K,load.lambda_x;load.lambda_y,status,step," || fail "header: $(head -1 "$work/results.csv")"
# Every job ran its 40 steps at its own stretch; the softer layer at 0.6 stores less energy than the stiffer one.
awk -F, 'NR > 1 { if ($4 != "finished" || $5 != 40) bad = 1; if ($7 != $3) bad = 1 } END { exit bad }' "$work/results.csv" ||
  fail "rows: $(cat "$work/results.csv")"
e_soft=$(awk -F, '$1 == "job_0001" { print $9 }' "$work/results.csv")
e_stiff=$(awk -F, '$1 == "job_0003" { print $9 }' "$work/results.csv")
awk -v a="$e_soft" -v b="$e_stiff" 'BEGIN { exit !(a < b) }' || fail "U_ref(K=2) $e_soft not below U_ref(K=30) $e_stiff"

# A job's status is its own: one interrupted by SIGTERM is reported so, and
# collect exits 1.
"$SULCI" run "$work/sweep/jobs/job_0002/scenario.json" --out "$work/sweep/jobs/job_0002/out" \
  --force --quiet --set run.steps=100000000 &
pid=$!
sleep 1
kill -TERM $pid
wait $pid || true
set +e
"$SULCI" collect "$work/sweep" --out "$work/late.csv" 2>/dev/null
rc=$?
set -e
[ $rc = 1 ] || fail "collect with an interrupted job should exit 1 (got $rc)"
grep -q '^job_0002,.*,interrupted,' "$work/late.csv" || fail "job 2 not reported interrupted: $(cat "$work/late.csv")"
[ "$(grep -c ',finished,' "$work/late.csv")" = 3 ] || fail "3 finished rows"

# A job whose results were edited into non-numbers is reported unreadable.
sed -i '3s/,[^,]*$/,nan/' "$work/sweep/jobs/job_0003/out/energy.csv"
"$SULCI" collect "$work/sweep" --out "$work/edited.csv" 2>/dev/null || true
grep -q '^job_0003,.*,unreadable$' "$work/edited.csv" || fail "job 3 not reported unreadable: $(cat "$work/edited.csv")"

# Paths with spaces, quotes and $ are safe in jobs.txt and slurm.sbatch.
odd="$work/it's a \$HOME \"sweep\""
"$SULCI" sweep "$work/spec.json" --out "$odd" 2> "$work/odd.log" || fail "sweep into an odd path: $(cat "$work/odd.log")"
head -1 "$odd/jobs.txt" | bash || fail "the first job of an odd path failed: $(head -1 "$odd/jobs.txt")"
[ -s "$odd/jobs/job_0001/out/state.ckpt" ] || fail "the odd path's job wrote nothing"
grep -q "jobs.txt' | bash" "$odd/slurm.sbatch" || fail "slurm.sbatch quotes its path: $(tail -1 "$odd/slurm.sbatch")"

# Bad input is named.
echo '{"vary": {"material.K": [0]}}' > "$work/bad.json"
if "$SULCI" sweep "$work/bad.json" --out "$work/bad" 2> "$work/bad.log"; then fail "bad spec accepted"; fi
grep -q "material.K = 0 is invalid" "$work/bad.log" || fail "bad spec message: $(cat "$work/bad.log")"
if "$SULCI" collect "$work/nothing" --out "$work/x.csv" 2> "$work/bad.log"; then fail "collect of a non-sweep accepted"; fi
grep -q "sulci sweep" "$work/bad.log" || fail "collect message"
echo "sweep end to end: ok"
