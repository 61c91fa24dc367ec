#!/usr/bin/env bash
# Kills runs with each stop signal and SIGKILL at random moments (and, for
# some, a second signal while the final files are written), resumes them,
# and compares the folder with an uninterrupted run's byte for byte.
# Usage: kill_test.sh PATH/TO/sulci [TRIALS]
set -u
sulci=$(realpath "$1")
trials=${2:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > kill.json <<'JSON'
{ "mesh": {"nx": 16, "ny": 16, "nz": 5}, "load": {"lambda_x": 0.6, "lambda_y": 0.6},
  "perturbation": {"amplitude": 0.05}, "run": {"steps": 15000}, "output": {"every": 50,
  "checkpoint_every": 100, "checkpoint_seconds": 0.05} }
JSON
"$sulci" run kill.json --out full --quiet
passed=0
failed=0
interrupted=0
signals=(INT TERM HUP QUIT KILL)
RANDOM=7  # the same moments on every run of the test
for t in $(seq "$trials"); do
  sig=${signals[$((t % 5))]}
  rm -rf run
  "$sulci" run kill.json --out run --quiet &
  pid=$!
  # Somewhere between the start and the end of the run.
  sleep "0.$((RANDOM % 9 + 1))$((RANDOM % 10))"
  kill -"$sig" $pid 2>/dev/null
  # Every third trial gets a second signal during the final write.
  [ $((t % 3)) -eq 0 ] && sleep 0.0$((RANDOM % 10)) && kill -"$sig" $pid 2>/dev/null
  wait $pid
  rc=$?
  if [ ! -s run/state.ckpt ]; then
    # Killed before its first checkpoint: nothing to resume, nothing lost.
    echo "trial $t: SIG$sig (rc $rc) before the first checkpoint"
    passed=$((passed + 1))
    continue
  fi
  "$sulci" resume run --quiet 2>resume.err
  same=1
  for f in energy.csv state.ckpt scenario.json; do cmp -s "full/$f" "run/$f" || same=0; done
  [ "$(ls run | sort | tr '\n' ' ')" = "$(ls full | sort | tr '\n' ' ')" ] || same=0
  if [ $same -eq 1 ]; then
    passed=$((passed + 1))
    [ $rc -ne 0 ] && interrupted=$((interrupted + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: trial $t: SIG$sig (rc $rc), resumed folder differs: $(ls run) $(cat resume.err)"
  fi
done
echo "kill trials: $interrupted interrupted mid-run and resumed identical"
# A test that never interrupts a run proves nothing.
[ "$interrupted" -ge $((trials / 2)) ] || { echo "FAILED: only $interrupted trials interrupted a run"; failed=$((failed + 1)); }
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
