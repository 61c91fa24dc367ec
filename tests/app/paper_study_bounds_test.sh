#!/usr/bin/env bash
# The reduced studies of docs/relaxed_resolution.md and docs/morphology.md,
# run through the CLI exactly as tools/reproduce.sh relaxed and
# tools/morphology_study.sh run them, with bounds taken from those studies.
#   paper_study_bounds_test.sh PATH/TO/sulci SOURCE_DIR
set -u
sulci=$(realpath "$1")
src=$(realpath "$2")
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"
relaxed=$src/assets/scenarios/paper/relaxed
# within X LO HI: LO <= X <= HI (numbers as awk reads them)
within() { awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x >= lo - 1e-9 && x <= hi + 1e-9) }'; }
num() { sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" "$1" | head -1; }

# --- Relaxed thresholds at h = 6 a and 8 a -------------------------------
# unload H COARSE_TO: a 3h x 3h layer grown at 0.54 (500 h damped steps from
# noise 0.1 a), unloaded by Newton stages 0.02 apart to COARSE_TO and then
# 0.0025 apart, every stage to 1e-7 mu a^2; prints relaxed_thresholds.sh's line.
unload() {
  local h=$1 to=$2
  local mesh=(--set "mesh.nx=$((3 * h))" --set "mesh.ny=$((3 * h))" --set "mesh.nz=$((h + 1))")
  "$sulci" run "$relaxed/grow.json" "${mesh[@]}" --set "run.steps=$((500 * h))" --out "g$h" --quiet
  "$sulci" run "$relaxed/unload_coarse.json" "${mesh[@]}" --set "protocol.target=$to" --from "g$h/state.ckpt" \
    --out "c$h" --quiet
  "$sulci" run "$relaxed/unload_fine.json" "${mesh[@]}" --set "load.lambda_x=$to" --set "load.lambda_y=$to" \
    --set protocol.target=0.67 --from "c$h/state.ckpt" --out "f$h" --quiet
  bash "$src/tools/relaxed_thresholds.sh" "f$h/protocol.csv"
}
# Measured brackets (upper ends): h = 6 a lambda* 0.6275, unfolding 0.6350;
# h = 8 a lambda* 0.6525, unfolding 0.6575 (docs/relaxed/thresholds.csv).
# A threshold may move by one increment (0.0025) before this fails.
read -r s6lo s6hi u6lo u6hi rel6 st6 < <(unload 6 0.60)
read -r s8lo s8hi u8lo u8hi rel8 st8 < <(unload 8 0.64)
check "h = 6 a: every fine stage ended relaxed ($rel6 of $st6)" test "$rel6" = "$st6"
check "h = 8 a: every fine stage ended relaxed ($rel8 of $st8)" test "$rel8" = "$st8"
check "h = 6 a: lambda* bracketed ($s6lo, $s6hi] near 0.6275" within "$s6hi" 0.6250 0.6300
check "h = 6 a: unfolding bracketed ($u6lo, $u6hi] near 0.6350" within "$u6hi" 0.6325 0.6375
check "h = 8 a: lambda* bracketed ($s8lo, $s8hi] near 0.6525" within "$s8hi" 0.6500 0.6550
check "h = 8 a: unfolding bracketed ($u8lo, $u8hi] near 0.6575" within "$u8hi" 0.6550 0.6600
check "lambda* comes before the unfolding (h = 6 a: $s6hi <= $u6hi; 8 a: $s8hi <= $u8hi)" \
  awk -v a="$s6hi" -v b="$u6hi" -v c="$s8hi" -v d="$u8hi" 'BEGIN { exit !(a <= b && c <= d) }'
# The finer lattice holds its sulci further, but no lattice may pass the
# continuum T-point (lambda_x sqrt(lambda_y) = 0.647, isotropic 0.7482).
check "the finer lattice unfolds later ($u6hi -> $u8hi), both before the T-point 0.7482" \
  awk -v a="$u6hi" -v b="$u8hi" 'BEGIN { exit !(a < b && b < 0.7482) }'

# --- The T-point study's plane-strain strips at h = 8 a and 16 a ---------
# As tools/tpoint_study.sh runs them (tools/study_lib.sh). Measured upper
# ends of the unfolding brackets: 0.4900 and 0.5600 (docs/tpoint/thresholds.csv).
SULCI=$sulci
RUNS=$work
export PLANE_STRAIN=1
# shellcheck source=../../tools/study_lib.sh
source "$src/tools/study_lib.sh"
# A caller's start stretch gives way to the fine run's (sulci run refuses a
# key set twice; the Fig. 4 and refined studies pass load.lambda_x).
without_keys "load.lambda_x protocol.target" --set mesh.nx=24 --set load.lambda_x=0.5 --from s.ckpt \
  --set protocol.target=0.7 --set load.lambda_y=0.6
check "without_keys drops the named --set pairs and keeps the rest (${KEPT_ARGS[*]})" \
  test "${KEPT_ARGS[*]}" = "--set mesh.nx=24 --from s.ckpt --set load.lambda_y=0.6"
strip() {
  local h=$1 mesh=(--set "mesh.nx=$((4 * $1))" --set "mesh.nz=$(($1 + 1))")
  run "grow_h$h" "$src/assets/scenarios/paper/tpoint/grow.json" "${mesh[@]}" \
    --set "run.steps=$((2500 * h))" 2>/dev/null
  bracketed_unloading "K30_h$h" "$work/grow_h$h/state.ckpt" "$src/assets/scenarios/paper/tpoint/unload.json" \
    "${mesh[@]}" 2>/dev/null
}
read -r _ _ t8lo t8hi t8rel t8st < <(strip 8)
read -r _ _ t16lo t16hi t16rel t16st < <(strip 16)
check "strips: every fine stage relaxed ($t8rel of $t8st, $t16rel of $t16st)" \
  test -n "$t8st" -a -n "$t16st" -a "$t8rel $t16rel" = "$t8st $t16st"
check "strip h = 8 a unfolds in ($t8lo, $t8hi] near 0.4900" within "$t8hi" 0.4875 0.4925
check "strip h = 16 a unfolds in ($t16lo, $t16hi] near 0.5600" within "$t16hi" 0.5575 0.5625
check "the finer strip unfolds later, both below the T-point 0.647" \
  awk -v a="$t8hi" -v b="$t16hi" 'BEGIN { exit !(a < b && b < 0.647) }'

# --- Morphology at h = 8 a on both meshes --------------------------------
# morph NAME KIND NX NY: a 4h x 4h layer grown as tools/morphology_study.sh
# grows it (4000 damped steps at 0.54 from noise 0.1 a), then analysed.
morph() {
  cat > "$1.json" <<JSON
{ "mesh": {"kind": "$2", "nx": $3, "ny": $4, "nz": 9}, "load": {"lambda_x": 0.54, "lambda_y": 0.54},
  "perturbation": {"amplitude": 0.1, "seed": 1}, "run": {"steps": 4000}, "output": {"every": 500} }
JSON
  "$sulci" run "$1.json" --out "$1" --quiet && "$sulci" analyse "$1/state.ckpt" --out "$1/analysis" 2>/dev/null
}
# Measured (docs/morphology/morphology.csv): rect 94 % of the sulci's length
# within 15 degrees of a lattice axis, hex 33 % (a third when no direction is preferred).
morph rect rect 32 32
morph hex hex 30 38
rect_share=$(num rect/analysis/analysis.json axis_share)
hex_share=$(num hex/analysis/analysis.json axis_share)
check "the rectangular lattice aligns the h = 8 a sulci with its axes (axis share $rect_share >= 0.85)" \
  within "$rect_share" 0.85 1
check "the hexagonal lattice does not (axis share $hex_share <= 0.5)" within "$hex_share" 0 0.5
check "the two meshes differ in bias by at least 0.4 ($rect_share against $hex_share)" \
  awk -v r="$rect_share" -v x="$hex_share" 'BEGIN { exit !(r - x >= 0.4) }'

echo "paper_study_bounds: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
