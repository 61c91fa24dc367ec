#!/usr/bin/env bash
# Regenerates docs/reproduction.md: runs the paper's scenarios
# (assets/scenarios/paper/) with the release build, analyses and renders
# their states, plots their protocol tables (gnuplot) and writes the report
# with the paper's numbers beside the measured ones.
#   tools/reproduce.sh [EXPERIMENT...]   (default: all, quickest first)
# Experiments: resolution relaxed fig3 fig1 fig5 fig2 fig2c fig4 fig5b biot cycle
# (cycle_rect, cycle_hex) fig1hex.
# Runs already complete in build/reproduction/ are reused (delete a run's
# folder to redo it); the report always covers every experiment, marking
# those not run yet.
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/reproduction}
DOC=docs/reproduction.md
IMG=docs/reproduction
mkdir -p "$RUNS" "$IMG"
[ -x "$SULCI" ] || { echo "reproduce: build first (./setup.sh run builds $SULCI)" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "reproduce: gnuplot is missing (apt-get install gnuplot-nox)" >&2; exit 1; }

# shellcheck source=study_lib.sh
source tools/study_lib.sh

# run NAME SCENARIO [--set KEY=VALUE ...]: a headless run into $RUNS/NAME,
# its wall time in NAME/seconds; skipped when done before with the same
# arguments, refused when done with others.
run() {
  local name=$1 scenario=$2
  shift 2
  local dir=$RUNS/$name
  same_request "$dir" "$scenario" "$@" || exit 1
  if [ -f "$dir/seconds" ]; then return 0; fi
  local start
  start=$(date +%s)
  # A run killed part way (status still "running", or "interrupted")
  # continues from its last checkpoint; anything else starts again.
  if [ -f "$dir/state.ckpt" ] && grep -qxE 'running|interrupted' "$dir/status.txt" 2>/dev/null; then
    echo "reproduce: resuming $name"
    "$SULCI" resume "$dir" --quiet
  else
    echo "reproduce: running $name ($scenario $*)"
    "$SULCI" run "$scenario" --out "$dir" --force --quiet "$@" --frames "${FRAMES:-500}" --width 960 --height 540
    record_request "$dir" "$scenario" "$@"
  fi
  echo "${FRAMES:-500}" > "$dir/frame_every"
  echo $(($(date +%s) - start)) > "$dir/seconds"
}

# scan NAME SCENARIO SIDES [--set KEY=VALUE ...]: a unit-cell scan
# (sulci scan) into $RUNS/NAME, its summary line in NAME/scan.log.
scan() {
  local name=$1 scenario=$2 sides=$3
  shift 3
  local dir=$RUNS/$name
  if [ -f "$dir/seconds" ]; then return 0; fi
  echo "reproduce: scanning $name ($scenario, sides $sides h, $*)"
  mkdir -p "$dir"
  local start
  start=$(date +%s)
  "$SULCI" scan "$scenario" --sides "$sides" --out "$dir" --force "$@" 2> "$dir/scan.log"
  echo $(($(date +%s) - start)) > "$dir/seconds"
}

# sweep NAME SPEC: a parameter sweep (sulci sweep) into $RUNS/NAME, its jobs
# run two at a time with GNU parallel, merged into NAME/results.csv.
sweep() {
  local name=$1 spec=$2
  local dir=$RUNS/$name
  if [ -f "$dir/seconds" ]; then return 0; fi
  command -v parallel >/dev/null || { echo "reproduce: GNU parallel is missing (apt-get install parallel)" >&2; exit 1; }
  echo "reproduce: sweeping $name ($spec)"
  local start
  start=$(date +%s)
  "$SULCI" sweep "$spec" --out "$dir" --force 2> /dev/null
  SULCI=$SULCI parallel -j 2 < "$dir/jobs.txt"
  "$SULCI" collect "$dir" --out "$dir/results.csv" 2> /dev/null
  echo $(($(date +%s) - start)) > "$dir/seconds"
}

# Stretches of the Fig. 2c unit-cell scans, and their relaxation: FIRE
# needs far more than the molds' default 4000 steps after release (the
# cusps sharpen slowly: at 0.54 the hexagonal cell's U/U_ref still falls
# from 0.968 at 4000 to 0.949 at 16000 steps), so each gets 12000.
FIG2C_LAMBDAS=(0.54 0.58 0.62 0.66)
FIG2C_RELAX=(--set protocol.max_steps=12000)

# Resolutions (h / a) of the relaxed study: a 3 h x 3 h box, sulcified
# by the damped dynamics at 0.54 (500 h steps), then unloaded by Newton
# stages: 0.02 apart to 0.64, then 0.0025 apart to 0.76 at tolerances
# 1e-7 and 5e-8 mu a^2 (docs/relaxed_resolution.md).
RELAXED_H=(${RELAXED_H:-8 12 16 20 24})

# Stretches of the linear-threshold runs (biot).
BIOT_LAMBDAS=(0.66 0.64 0.62 0.60 0.58)

# column FILE NAME: the index of a CSV column.
column() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

# unfolding FILE [PHASE] [COLUMN]: the first stage's lambda (lambda_x, or
# the column given) at which, after sulci were seen, no contact and no
# sulcus is left.
unfolding() {
  local f=$1 phase=${2:-} measure=${3:-lambda_x}
  awk -F, -v c="$(column "$f" contacts)" -v i="$(column "$f" sulci_I)" -v y="$(column "$f" sulci_Y)" \
    -v n="$(column "$f" networks)" -v l="$(column "$f" "$measure")" -v p="$(column "$f" phase)" \
    -v want="$phase" 'NR > 1 && (want == "" || $p == want) {
      folded = $c > 0 || $i + $y + $n > 0
      if (folded) seen = 1
      else if (seen) { printf "%.3f", $l; found = 1; exit }
    } END { if (!found) printf "none" }' "$f"
}

# stage_table FILE: the protocol's stages as a Markdown table.
stage_table() {
  local f=$1
  echo "| stage | phase | lambda_x | lambda_y | U/U_ref | contacts | I | Y | networks | steps |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  awk -F, -v s="$(column "$f" stage)" -v p="$(column "$f" phase)" -v lx="$(column "$f" lambda_x)" \
    -v ly="$(column "$f" lambda_y)" -v u="$(column "$f" energy_ratio)" -v c="$(column "$f" contacts)" \
    -v i="$(column "$f" sulci_I)" -v y="$(column "$f" sulci_Y)" -v n="$(column "$f" networks)" \
    -v st="$(column "$f" steps)" 'NR > 1 {
      printf "| %d | %s | %.3f | %.3f | %.5f | %d | %d | %d | %d | %d |\n", $s, $p, $lx, $ly, $u, $c, $i, $y, $n, $st }' "$f"
}

# frame_at DIR STEP: the last frame written by STEP (frames are
# numbered in order, one every NAME/frame_every steps from step 0).
frame_at() {
  local every f
  every=$(cat "$1/frame_every" 2>/dev/null || echo 500)
  f=$(printf "%s/frames/frame_%06d.png" "$1" $(($2 / every)))
  [ -f "$f" ] && echo "$f"
  return 0
}

# stage_step FILE LAMBDA: the step at which the stage at lambda_x ended.
stage_step() {
  awk -F, -v lx="$(column "$1" lambda_x)" -v st="$(column "$1" step)" -v want="$2" \
    'NR > 1 && ($lx - want < 1e-6 && want - $lx < 1e-6) { print $st; exit }' "$1"
}

# plot_stages FILE PNG TITLE XCOL: U/U_ref and sulcus counts against a lambda column.
plot_stages() {
  local f=$1 png=$2 title=$3 x=${4:-lambda_x}
  gnuplot <<GP
set terminal pngcairo size 900,420 font "DejaVu Sans,11" noenhanced
set output "$png"
set datafile separator ","
set key autotitle columnhead outside right
set multiplot layout 1,2 title "$title"
set xlabel "$x"
set ylabel "U / U_ref"
plot "$f" using (column("$x")):(column("energy_ratio")) with linespoints pt 7 ps 0.6 title "U/U_ref"
set ylabel "count"
plot "$f" using (column("$x")):(column("sulci_I")) with linespoints pt 7 ps 0.6 title "I", \
     "" using (column("$x")):(column("sulci_Y")) with linespoints pt 5 ps 0.6 title "Y", \
     "" using (column("$x")):(column("networks")) with linespoints pt 9 ps 0.6 title "networks"
unset multiplot
GP
}

copy_frame() {  # copy_frame DIR FILE LAMBDA NAME: the frame at the end of a stage
  local step frame
  step=$(stage_step "$2" "$3")
  [ -n "$step" ] || return 0
  frame=$(frame_at "$1" "$step")
  [ -n "$frame" ] && cp "$frame" "$IMG/$4"
  echo "$4"
}

want() { [ $# -eq 0 ] && return 0; local e; for e in "${SELECTED[@]}"; do [ "$e" = "$1" ] && return 0; done; return 1; }
SELECTED=("$@")
if [ ${#SELECTED[@]} -eq 0 ]; then SELECTED=(resolution relaxed fig3 fig1 fig5 fig2 fig2c fig4 fig5b biot cycle fig1hex); fi

# Rectangular-lattice runs use the fast force pass (matches the reference
# pass to 5e-6 of the largest force; README); the hexagonal mesh has only
# the reference pass.
FAST=(--set dynamics.kernel=fast)
for e in "${SELECTED[@]}"; do
  case $e in
    resolution)
      for f in assets/scenarios/paper/resolution/unload_nz*.json; do
        n=$(basename "$f" .json)
        run "res_$n" "$f"
      done ;;
    relaxed)
      R=assets/scenarios/paper/relaxed
      for h in "${RELAXED_H[@]}"; do
        mesh=(--set "mesh.nx=$((3 * h))" --set "mesh.ny=$((3 * h))" --set "mesh.nz=$((h + 1))")
        run "relaxed_h${h}_grow" "$R/grow.json" "${mesh[@]}" --set "run.steps=$((500 * h))"
        run "relaxed_h${h}_coarse" "$R/unload_coarse.json" "${mesh[@]}" --from "$RUNS/relaxed_h${h}_grow/state.ckpt"
        run "relaxed_h${h}_fine" "$R/unload_fine.json" "${mesh[@]}" --from "$RUNS/relaxed_h${h}_coarse/state.ckpt"
        run "relaxed_h${h}_half_tol" "$R/unload_fine.json" "${mesh[@]}" --set protocol.tolerance=5e-8 \
          --from "$RUNS/relaxed_h${h}_coarse/state.ckpt"
      done ;;
    fig3) run fig3 assets/scenarios/default.json "${FAST[@]}" ;;
    fig1) run fig1 assets/scenarios/paper/fig1_unloading.json "${FAST[@]}" ;;
    fig5) run fig5 assets/scenarios/paper/fig5_K2.json "${FAST[@]}" ;;
    fig2)
      FRAMES=100000 run fig2_square assets/scenarios/paper/fig2_square_I.json "${FAST[@]}"
      FRAMES=100000 run fig2_hex assets/scenarios/paper/fig2_hex_Y.json "${FAST[@]}" ;;
    fig2c)
      for l in "${FIG2C_LAMBDAS[@]}"; do
        stretch=(--set "load.lambda_x=$l" --set "load.lambda_y=$l")
        scan "fig2c_square_$l" assets/scenarios/paper/fig2_square_I.json 3:4:0.5 "${stretch[@]}" \
          "${FIG2C_RELAX[@]}" "${FAST[@]}"
        scan "fig2c_hex_$l" assets/scenarios/paper/fig2_hex_Y.json 2:3:0.5 "${stretch[@]}" \
          "${FIG2C_RELAX[@]}" "${FAST[@]}"
      done ;;
    fig5b) sweep fig5b assets/scenarios/paper/fig5_morphology_sweep.json ;;
    biot)
      # Where the flat layer stops being stable on this lattice: damped
      # steps from small noise at fixed isotropic stretch.
      for l in "${BIOT_LAMBDAS[@]}"; do
        run "biot_$l" assets/scenarios/default.json --set mesh.nx=36 --set mesh.ny=36 --set mesh.nz=13 \
          --set "load.lambda_x=$l" --set "load.lambda_y=$l" --set perturbation.amplitude=0.01 \
          --set run.steps=8000 "${FAST[@]}"
      done ;;
    fig4)
      for r in 0 0.5 0.85; do run "fig4_$r" "assets/scenarios/paper/fig4_ratio_$r.json" "${FAST[@]}"; done ;;
    cycle | cycle_rect | cycle_hex)
      [ "$e" = cycle_hex ] || run cycle_rect assets/scenarios/paper/supplement_cycle_rect.json "${FAST[@]}"
      [ "$e" = cycle_rect ] || run cycle_hex assets/scenarios/paper/supplement_cycle_hex.json ;;
    # The hexagonal mesh has only the reference pass: the unloading runs on
    # 63 x 72 x 13 nodes (h = 12 a as the rectangular run, a 5.2 h box)
    # with stages of at most 1000 steps, about half an hour here.
    fig1hex) run fig1hex assets/scenarios/paper/fig1_unloading_hex.json --set mesh.nx=63 --set mesh.ny=72 \
      --set protocol.max_steps=1000 ;;
    *) echo "reproduce: unknown experiment $e" >&2; exit 2 ;;
  esac
done

# REPORT=0 runs the experiments without rewriting the report.
if [ "${REPORT:-1}" = 1 ]; then source tools/reproduce_report.sh; fi
