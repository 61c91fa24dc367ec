#!/usr/bin/env bash
# Relaxed unloading thresholds on fine lattices reached by `sulci refine`.
# Each entry H:FACTOR[:LAMBDA] takes the relaxed sulcified branch's state at LAMBDA
# (default $LAMBDA0; past the branch's end it is carried there by Newton stages)
# on the rectangular 3 h x 3 h layer of thickness H a
# (tools/relaxed_branch_study.sh, runs in $BRANCH_RUNS), carries it onto the
# lattice with FACTOR times the nodes (h = H FACTOR a; factor 3 nests the new
# elements in the old ones), relaxes it there by Newton and unloads it by
# stages relaxed to 1e-7 mu a^2: 0.02 apart to the first flat stage, then
# again from 0.04 below it 0.0025 apart (tools/study_lib.sh). Every stage may
# take $MAX_ITERATIONS Newton iterations. Resumable: each run is a folder in
# $RUNS. Writes docs/$NAME.md and docs/$NAME/thresholds.csv.
#   FROM="8:3 12:2:0.66" tools/refined_unloading_study.sh
#   (SULCI=build/release/app/sulci, RUNS=build/$NAME, BRANCH_RUNS=build/relaxed_branch,
#    LAMBDA0=0.61, MAX_ITERATIONS=2000; REPORT_ONLY=1 writes the page only)
set -euo pipefail
cd "$(dirname "$0")/.."
NAME=${NAME:-refined_unloading}
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/$NAME}
BRANCH_RUNS=${BRANCH_RUNS:-build/relaxed_branch}
FROM=${FROM:-8:3}
LAMBDA0=${LAMBDA0:-0.61}
MAX_ITERATIONS=${MAX_ITERATIONS:-2000}
OUT=docs/$NAME
DOC=docs/$NAME.md
mkdir -p "$RUNS" "$OUT"
# shellcheck source=study_lib.sh
source tools/study_lib.sh

csv=$OUT/thresholds.csv
echo "from_h,factor,lambda_refined,h,nodes,energy_ratio_start,residual_start,relaxed_start,iterations_start,I_start,Y_start,networks_start,star_lo,star_hi,unfold_lo,unfold_hi,relaxed,stages,seconds" > "$csv"
rows=""
missing=""
for entry in $FROM; do
  # H:FACTOR[:LAMBDA]: refine at LAMBDA (default $LAMBDA0).
  IFS=: read -r from_h factor lambda <<< "$entry"
  lambda=${lambda:-$LAMBDA0}
  h=$((from_h * factor))
  # The run's name leaves out lambda where it is the default $LAMBDA0: change
  # LAMBDA0 only with a new RUNS.
  id=rect_h${h}_from${from_h}$([ "$lambda" = "$LAMBDA0" ] || echo "_at$lambda")
  to=""
  source_state=$(stage_state "$BRANCH_RUNS/rect_h${from_h}_branch" "$lambda")
  if [ -z "$source_state" ]; then
    # Past the branch's last stage: carry its $LAMBDA0 state on by Newton
    # stages 0.01 apart (the branch's own scenario) to lambda.
    branch_end=$(stage_state "$BRANCH_RUNS/rect_h${from_h}_branch" "$LAMBDA0")
    if [ -z "$branch_end" ]; then
      missing+=" h = $h a (no relaxed branch state at $LAMBDA0 for h = $from_h a);"
      continue
    fi
    # shellcheck disable=SC2207
    coarse=($(layer rect "$from_h"))
    to=rect_h${from_h}_to$lambda
    run "$to" assets/scenarios/paper/relaxed/branch.json "${coarse[@]}" \
      --set "load.lambda_x=$LAMBDA0" --set "load.lambda_y=$LAMBDA0" \
      --set "protocol.target=$lambda" --from "$branch_end" ||
      { missing+=" h = $h a (its coarse state at $lambda is not ready);"; continue; }
    source_state=$(stage_state "$RUNS/$to" "$lambda")
    [ -n "$source_state" ] || { missing+=" h = $h a (no coarse state at $lambda);"; continue; }
  fi
  refined=$RUNS/$id/refined.ckpt
  mkdir -p "$RUNS/$id"
  if [ ! -f "$refined" ] && [ -z "${REPORT_ONLY:-}" ]; then
    "$SULCI" refine "$source_state" --out "$refined.part" --factor "$factor" > "$RUNS/$id/refine.txt" 2>&1 ||
      { missing+=" h = $h a (refine refused: $RUNS/$id/refine.txt);"; continue; }
    mv "$refined.part" "$refined"
  fi
  [ -f "$refined" ] || { missing+=" h = $h a;"; continue; }
  # The refined lattice's mesh keys, as `sulci refine` printed them.
  # shellcheck disable=SC2207
  mesh=($(grep -o -- '--set mesh\.[a-z_]*=[0-9.e+-]*' "$RUNS/$id/refine.txt" | tr '\n' ' ' || true))
  [ "${#mesh[@]}" -gt 0 ] || { missing+=" h = $h a (no mesh keys in $RUNS/$id/refine.txt);"; continue; }
  args=("${mesh[@]}" --set material.K=30 --set "load.lambda_x=$lambda" --set "load.lambda_y=$lambda"
    --set "protocol.max_steps=$MAX_ITERATIONS")
  line=$(bracketed_unloading "$id" "$refined" assets/scenarios/paper/relaxed/unload_bracketed.json "${args[@]}")
  [ -n "$line" ] || { missing+=" h = $h a (not finished);"; continue; }
  read -r slo shi ulo uhi rel st <<< "$line"
  first=$RUNS/${id}_coarse/protocol.csv
  start=()
  for c in energy_ratio residual relaxed steps sulci_I sulci_Y networks; do start+=("$(stage_at "$first" "$lambda" "$c")"); done
  nodes=$(echo "${mesh[@]}" | sed -n 's/.*mesh.nx=\([0-9]*\).*mesh.ny=\([0-9]*\).*mesh.nz=\([0-9]*\).*/\1 x \2 x \3/p')
  secs=$(seconds_of ${to:+"$to"} "${id}_coarse" "${id}_to" "${id}_fine")
  echo "$from_h,$factor,$lambda,$h,$nodes,${start[0]},${start[1]},${start[2]},${start[3]},${start[4]},${start[5]},${start[6]},$slo,$shi,$ulo,$uhi,$rel,$st,$secs" >> "$csv"
  rows+="| $h | $from_h (x $factor) at $lambda | $nodes | $(printf %.6f "${start[0]}") ($([ "${start[2]}" = 1 ] && echo "relaxed, ${start[3]} iterations" || echo capped)) | ${start[4]} I, ${start[5]} Y, ${start[6]} networks | $(bracket_text "$slo" "$shi") | $(bracket_text "$ulo" "$uhi") | $rel of $st | $secs |"$'\n'
done

cat > "$DOC" <<DOC
# Relaxed unloading on refined lattices (3 h x 3 h box)

Generated by \`FROM="$FROM" tools/refined_unloading_study.sh\` (runs in \`$RUNS\`). Each row
takes a relaxed sulcified state on a coarser rectangular lattice at the lambda it names: the
relaxed branch's ([relaxed_branch.md](relaxed_branch.md): 3 h x 3 h, grown at 0.54 from noise,
relaxed by Newton at every 0.01 up to $LAMBDA0), carried past $LAMBDA0 by more such stages where
the row says so. It carries the state onto a lattice with FACTOR times the nodes along each
axis (\`sulci refine\`, the same box, the lattice spacing a divided by FACTOR), relaxes it there
and unloads it isotropically by Newton stages relaxed to a largest nodal force of 1e-7 mu a^2
(\`assets/scenarios/paper/relaxed/unload_bracketed.json\`, up to $MAX_ITERATIONS iterations a
stage): 0.02 apart to the first flat stage, then again from 0.04 below it 0.0025 apart. The
brackets come from the fine stages only, both stages of a bracket relaxed: lambda* where the
sulcified branch's U/U_ref reaches 1, the unfolding where the last folded stage (a sulcus or a
contact) is followed by a flat one. The seconds are the Newton runs' wall times on this 2-core
machine (1 thread, other jobs beside). K = 30 mu.

| h / a | from h / a (factor) at lambda | nodes | U/U_ref relaxed after refining | sulci there | lambda* (U/U_ref = 1) | unfolding | fine stages relaxed | seconds |
| --- | --- | --- | --- | --- | --- | --- | --- | --- |
$rows
$([ -z "$missing" ] || echo "Not run (or not finished):${missing%;}.")

The same layers grown from noise and unloaded from 0.54 are in
[relaxed_resolution.md](relaxed_resolution.md) (h = 8, 12 and 16 a); a refined row at a
resolution that also appears there compares the two routes.
${NOTE:-}

The table is also in [$NAME/thresholds.csv]($NAME/thresholds.csv).
DOC
echo "study: wrote $DOC" >&2
