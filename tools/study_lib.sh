# Shared by the threshold studies (sourced after SULCI and RUNS are set):
# resumable runs and a threshold found by a coarse and then a fine unloading.

# run NAME SCENARIO ARGS...: `sulci run` into $RUNS/NAME. A finished run
# (its "seconds" file) is kept, a killed one resumed from its checkpoint;
# returns 1 when the run failed, or under REPORT_ONLY when it has not run.
run() {
  local name=$1 scenario=$2 dir=$RUNS/$1
  shift 2
  same_request "$dir" "$scenario" "$@" || return 1
  [ -f "$dir/seconds" ] && return 0
  [ -n "${REPORT_ONLY:-}" ] && return 1
  local start
  start=$(date +%s)
  if [ -f "$dir/state.ckpt" ] && grep -qxE 'running|interrupted' "$dir/status.txt" 2>/dev/null; then
    echo "study: resuming $name" >&2
    "$SULCI" resume "$dir" --quiet || return 1
  else
    echo "study: $name" >&2
    "$SULCI" run "$scenario" --out "$dir" --force --quiet "$@" || return 1
    record_request "$dir" "$scenario" "$@"
  fi
  echo $(($(date +%s) - start)) > "$dir/seconds"
}

# record_request DIR SCENARIO ARGS...: what a run folder was made from
# (DIR/request.txt, one argument per line), for same_request.
record_request() {
  local dir=$1
  shift
  printf '%s\n' "$@" > "$dir/request.txt"
}

# same_request DIR SCENARIO ARGS...: true unless DIR holds a run made from
# another scenario or other arguments (a folder is reused by name, so a
# changed study would otherwise read stale results); folders from before
# request.txt existed are taken as they are.
same_request() {
  local dir=$1
  shift
  [ -f "$dir/request.txt" ] || return 0
  if [ "$(cat "$dir/request.txt")" != "$(printf '%s\n' "$@")" ]; then
    echo "study: $dir was run with other arguments (its request.txt: $(tr '\n' ' ' < "$dir/request.txt")); asked: $*; delete the folder to run it again" >&2
    return 1
  fi
}

# bracket_text LO HI: "(LO, HI]" to 4 decimals, or "not bracketed" for "-".
bracket_text() {
  if [ "$1" = - ] || [ -z "$1" ]; then echo "not bracketed"; else awk -v a="$1" -v b="$2" 'BEGIN { printf "(%.4f, %.4f]", a, b }'; fi
}

# threshold_plot_preamble PNG: the gnuplot lines every threshold-against-a/h
# plot starts with (a CSV with "-" for a missing bracket).
threshold_plot_preamble() {
  cat <<GP
set terminal pngcairo size 820,460 font "DejaVu Sans,11" noenhanced
set output "$1"
set datafile separator ","
set datafile missing "-"
set xlabel "a / h (lattice spacing over layer thickness)"
GP
}

# csv_column FILE NAME: the 1-based index of a CSV column.
csv_column() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

# stage_at FILE LAMBDA COLUMN: a column of the stage at lambda_x (to 1e-6).
stage_at() {
  awk -F, -v l="$(csv_column "$1" lambda_x)" -v want="$2" -v c="$(csv_column "$1" "$3")" \
    'NR > 1 && ($l - want < 1e-6 && want - $l < 1e-6) { print $c; exit }' "$1"
}

# first_flat FILE: lambda_x of the first relaxed stage with no sulcus and no
# contact that follows a folded stage (empty when there is none).
first_flat() {
  awk -F, -v l="$(csv_column "$1" lambda_x)" -v c="$(csv_column "$1" contacts)" \
    -v i="$(csv_column "$1" sulci_I)" -v y="$(csv_column "$1" sulci_Y)" \
    -v n="$(csv_column "$1" networks)" -v r="$(csv_column "$1" relaxed)" '
    NR > 1 { folded = $c > 0 || $i + $y + $n > 0
             if (seen && !folded && $r == 1) { printf "%.6f\n", $l; exit }
             if (folded) seen = 1 }' "$1"
}

# without_keys "KEY..." ARGS...: ARGS less each "--set KEY=VALUE" pair of the
# named keys, in the array KEPT_ARGS.
without_keys() {
  local keys=" $1 " skip=""
  shift
  KEPT_ARGS=()
  for a in "$@"; do
    if [ -n "$skip" ]; then
      skip=""
      [[ "$keys" == *" ${a%%=*} "* ]] && continue
      KEPT_ARGS+=(--set "$a")
    elif [ "$a" = --set ]; then
      skip=1
    else
      KEPT_ARGS+=("$a")
    fi
  done
  # A trailing --set with no value is handed on as it came.
  [ -z "$skip" ] || KEPT_ARGS+=(--set)
}

# bracketed_unloading NAME STATE SCENARIO ARGS...: unloads STATE with the
# Newton ramp SCENARIO (its increment coarse), finds the first flat stage,
# and unloads again from the coarse run's state 0.04 below it
# (output.stage_states) in stages 0.0025 apart to 0.03 past it (runs
# NAME_coarse, NAME_fine; NAME_to, the coarse stages again up to there, only
# where the coarse run kept no such state, as runs before stage states did).
# Both stretches start the fine run at that lambda, or lambda_x alone under
# PLANE_STRAIN=1 (lambda_y stays the scenario's 1) or LAMBDA_Y_FROM_RATIO=1
# (the ramp sets lambda_y from protocol.strain_ratio). Prints
# tools/relaxed_thresholds.sh's line of the fine run, or nothing. The fine
# path may keep a sulcus past the coarse run's first flat stage (the Fig. 4
# plane-strain layer at h = 8 a: flat at 0.48 in steps of 0.02, still folded
# at 0.485 in steps of 0.0025), hence the 0.03.
bracketed_unloading() {
  local name=$1 state=$2 scenario=$3
  shift 3
  run "${name}_coarse" "$scenario" "$@" --set output.stage_states=true --from "$state" || return 0
  local hi lo
  hi=$(first_flat "$RUNS/${name}_coarse/protocol.csv")
  [ -n "$hi" ] || { echo "study: $name: no unfolding within the coarse stages" >&2; return 0; }
  # Two coarse stages below, but not below the first (a start off the 0.02 grid, as Fig. 4's).
  local first
  first=$(awk -F, -v l="$(csv_column "$RUNS/${name}_coarse/protocol.csv" lambda_x)" 'NR == 2 { print $l }' \
    "$RUNS/${name}_coarse/protocol.csv")
  lo=$(awk -v x="$hi" -v f="$first" 'BEGIN { y = x - 0.04; printf "%.6f", y < f ? f : y }')
  local from
  from=$(stage_state "$RUNS/${name}_coarse" "$lo")
  if [ -z "$from" ]; then
    without_keys "protocol.target" "$@"
    run "${name}_to" "$scenario" "${KEPT_ARGS[@]}" --set "protocol.target=$lo" --from "$state" || return 0
    from=$RUNS/${name}_to/state.ckpt
  fi
  local start=(--set "load.lambda_x=$lo")
  [ -n "${PLANE_STRAIN:-}${LAMBDA_Y_FROM_RATIO:-}" ] || start+=(--set "load.lambda_y=$lo")
  # The caller's own start stretch and ramp give way to the fine run's
  # (`sulci run` refuses a key set twice).
  without_keys "load.lambda_x load.lambda_y protocol.target protocol.increment" "$@"
  run "${name}_fine" "$scenario" "${KEPT_ARGS[@]}" "${start[@]}" \
    --set "protocol.target=$(awk -v x="$hi" 'BEGIN { printf "%.6f", x + 0.03 }')" \
    --set protocol.increment=0.0025 --from "$from" || return 0
  "$(dirname "${BASH_SOURCE[0]}")/relaxed_thresholds.sh" "$RUNS/${name}_fine/protocol.csv"
}

# stage_state DIR LAMBDA: the kept state of DIR's stage at lambda_x = LAMBDA
# (within 1e-6), or nothing.
stage_state() {
  local stage file
  stage=$(awk -F, -v want="$2" 'NR > 1 && $4 - want < 1e-6 && want - $4 < 1e-6 {
    print $2; exit }' "$1/protocol.csv")
  [ -n "$stage" ] || return 0
  file=$(printf "%s/stages/stage_%06d.ckpt" "$1" "$stage")
  [ -f "$file" ] && echo "$file"
  return 0
}

# seconds_of NAME...: the summed wall seconds of finished runs (a run that
# was not needed, as NAME_to beside stage states, counts nothing).
seconds_of() {
  local s=0 n
  for n in "$@"; do [ -f "$RUNS/$n/seconds" ] && s=$((s + $(cat "$RUNS/$n/seconds"))); done
  echo "$s"
}

# layer KIND H: the --set arguments of a 3 h x 3 h layer. The triangular
# lattice's rows are sqrt(3) / 2 a apart: an even count near 3 h / that,
# with the box set to exactly 3 h x 3 h.
layer() {
  local h=$2
  if [ "$1" = hex ]; then
    local ny
    ny=$(awk -v h="$h" 'BEGIN { n = int(3 * h / 0.8660254 + 0.5); print n + n % 2 }')
    echo "--set mesh.kind=hex --set mesh.nx=$((3 * h)) --set mesh.ny=$ny --set mesh.nz=$((h + 1))" \
      "--set mesh.side_x=3 --set mesh.side_y=3"
  else
    echo "--set mesh.kind=rect --set mesh.nx=$((3 * h)) --set mesh.ny=$((3 * h)) --set mesh.nz=$((h + 1))"
  fi
}
