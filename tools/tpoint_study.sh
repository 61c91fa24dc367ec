#!/usr/bin/env bash
# The continuum T-point for K = 30 mu, by the paper's own reading ("sulci
# vanish when their size becomes comparable to the mesh spacing"): a
# plane-strain strip (lambda_y = 1, 4 h x 4 a, periodic) is grown to sulci
# at lambda_x = 0.40 by the damped dynamics, then unloaded by Newton stages
# relaxed to 1e-7 mu a^2, first 0.02 apart to find the unfolding, then
# 0.0025 apart around it. A relaxed sulcus shrinks as lambda_x nears the
# T-point, so each lattice unfolds when its sulcus is a few a deep, and the
# unfolding lambda_x approaches the T-point as a / h -> 0. The same is done
# at K = 1000 mu (grown at K = 30 mu, then unloaded at 1000), which checks
# the method against the incompressible T-point 0.647 (Hohlfeld &
# Mahadevan). Each run is a folder in $RUNS, so an interrupted study
# resumes; writes docs/tpoint.md, docs/tpoint/thresholds.csv and its plot.
#   tools/tpoint_study.sh    (SULCI=build/release/app/sulci RUNS=build/tpoint
#                             H="8 16 32 64" KS="30 1000")
#   REPORT_ONLY=1 tools/tpoint_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/tpoint}
H=${H:-8 16 32 64}
KS=${KS:-30 1000}
T=assets/scenarios/paper/tpoint
OUT=docs/tpoint
DOC=docs/tpoint.md
mkdir -p "$RUNS" "$OUT"

# run NAME SCENARIO ARGS...: a finished run is kept, a killed one resumed.
run() {
  local name=$1 scenario=$2 dir=$RUNS/$1
  shift 2
  [ -f "$dir/seconds" ] && return 0
  [ -n "${REPORT_ONLY:-}" ] && return 1
  local start
  start=$(date +%s)
  if [ -f "$dir/state.ckpt" ] && grep -qxE 'running|interrupted' "$dir/status.txt" 2>/dev/null; then
    echo "tpoint study: resuming $name" >&2
    "$SULCI" resume "$dir" --quiet || return 1
  else
    echo "tpoint study: $name" >&2
    "$SULCI" run "$scenario" --out "$dir" --force --quiet "$@" || return 1
  fi
  echo $(($(date +%s) - start)) > "$dir/seconds"
}
column() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
# first_flat FILE: lambda_x of the first relaxed stage with no sulcus and no
# contact after a folded one.
first_flat() {
  awk -F, -v l="$(column "$1" lambda_x)" -v c="$(column "$1" contacts)" -v i="$(column "$1" sulci_I)" \
    -v y="$(column "$1" sulci_Y)" -v n="$(column "$1" networks)" -v r="$(column "$1" relaxed)" '
    NR > 1 { folded = $c > 0 || $i + $y + $n > 0
             if (seen && !folded && $r == 1) { printf "%.4f\n", $l; exit }
             if (folded) seen = 1 }' "$1"
}

rows=()
for K in $KS; do
  for h in $H; do
    mesh=(--set "mesh.nx=$((4 * h))" --set "mesh.nz=$((h + 1))")
    grown=$RUNS/grow_h$h
    run "grow_h$h" "$T/grow.json" "${mesh[@]}" --set "run.steps=$((2500 * h))" || continue
    stiff=(--set "material.K=$K")
    run "coarse_K${K}_h$h" "$T/unload.json" "${mesh[@]}" "${stiff[@]}" --from "$grown/state.ckpt" || continue
    hi=$(first_flat "$RUNS/coarse_K${K}_h$h/protocol.csv")
    [ -n "$hi" ] || { echo "tpoint study: K = $K, h = $h: no unfolding up to 0.72" >&2; continue; }
    # Back to 0.04 below the first flat stage by the same stages, then 0.0025 apart.
    lo=$(awk -v x="$hi" 'BEGIN { printf "%.2f", x - 0.04 }')
    run "to_K${K}_h$h" "$T/unload.json" "${mesh[@]}" "${stiff[@]}" --set "protocol.target=$lo" \
      --from "$grown/state.ckpt" || continue
    run "fine_K${K}_h$h" "$T/unload.json" "${mesh[@]}" "${stiff[@]}" --set "load.lambda_x=$lo" \
      --set "protocol.target=$(awk -v x="$hi" 'BEGIN { printf "%.4f", x + 0.005 }')" \
      --set protocol.increment=0.0025 --from "$RUNS/to_K${K}_h$h/state.ckpt" || continue
    read -r slo shi ulo uhi rel st < <(tools/relaxed_thresholds.sh "$RUNS/fine_K${K}_h$h/protocol.csv")
    secs=0
    for d in grow_h$h coarse_K${K}_h$h to_K${K}_h$h fine_K${K}_h$h; do secs=$((secs + $(cat "$RUNS/$d/seconds"))); done
    rows+=("$K,$h,$(awk -v h="$h" 'BEGIN { printf "%.5f", 1 / h }'),$slo,$shi,$ulo,$uhi,$rel,$st,$secs")
  done
done

csv=$OUT/thresholds.csv
{
  echo "K,h,a_over_h,star_lo,star_hi,unfold_lo,unfold_hi,relaxed,stages,seconds"
  printf '%s\n' "${rows[@]}"
} > "$csv"

# fit K N: the unfolding (bracket midpoints) extrapolated to a / h = 0 by a
# straight line through the finest N resolutions of that K ("-" if fewer).
fit() {
  awk -F, -v K="$1" -v n="$2" '
    NR > 1 && $1 == K && $6 != "-" { m++; x[m] = $3; y[m] = ($6 + $7) / 2 }
    END {
      if (m < n) { print "-"; exit }
      # rows come coarse to fine (h ascending), so the finest n are the last n
      for (i = m - n + 1; i <= m; i++) { sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i] }
      b = (n * sxy - sx * sy) / (n * sxx - sx * sx); printf "%.4f\n", (sy - b * sx) / n
    }' "$csv"
}
table=""
for r in "${rows[@]}"; do
  IFS=, read -r K h _ slo shi ulo uhi rel st secs <<< "$r"
  fmt() { [ "$1" = - ] && echo "not bracketed" || awk -v a="$1" -v b="$2" 'BEGIN { printf "(%.4f, %.4f]", a, b }'; }
  table+="| $K | $h | $((4 * h)) x 4 x $((h + 1)) | $(fmt "$slo" "$shi") | $(fmt "$ulo" "$uhi") | $rel of $st | $secs |"$'\n'
done
extrap=""
for K in $KS; do
  extrap+="| $K | $(fit "$K" 2) | $(fit "$K" 3) |"$'\n'
done

gnuplot <<GP
set terminal pngcairo size 820,460 font "DejaVu Sans,11" noenhanced
set output "$OUT/thresholds.png"
set datafile separator ","
set datafile missing "-"
set xlabel "a / h (lattice spacing over layer thickness)"
set ylabel "lambda_x at unfolding (plane strain, lambda_y = 1)"
set key bottom left
set xrange [0:0.13]
plot "< awk -F, 'NR == 1 || \$1 == 30' $csv" using 3:((column("unfold_lo") + column("unfold_hi")) / 2):"unfold_lo":"unfold_hi" with yerrorbars pt 7 title "K = 30 mu, bracket", \
     "< awk -F, 'NR == 1 || \$1 == 1000' $csv" using 3:((column("unfold_lo") + column("unfold_hi")) / 2):"unfold_lo":"unfold_hi" with yerrorbars pt 5 title "K = 1000 mu, bracket", \
     0.647 with lines dt 2 title "T-point, incompressible (Hohlfeld & Mahadevan): 0.647"
GP

cat > "$DOC" <<EOF
# The T-point for K = 30 mu

Generated by \`tools/tpoint_study.sh\` (runs in \`build/tpoint\`). The T-point is the stretch
below which a sulcus lowers the energy of a compressed half-space; Hohlfeld and Mahadevan give
lambda_x sqrt(lambda_y) = 0.647 for an incompressible neo-Hookean solid in plane strain. The
paper's layer has K = 30 mu, and its own note on Fig. 4 says how a lattice meets it: a relaxed
sulcus shrinks as lambda nears the T-point, and "sulci vanish when their size becomes comparable
to the mesh spacing". So a lattice's unfolding approaches the T-point from below as a / h -> 0.

How it was computed: a periodic plane-strain strip (\`assets/scenarios/paper/tpoint/\`),
(4 h) x 4 x (h + 1) nodes with lambda_y = 1, clamped base, is grown to sulci at lambda_x = 0.40
from noise of 0.1 a (2500 h / a damped steps, K = 30 mu), then unloaded in lambda_x by Newton
stages relaxed to a largest nodal force of 1e-7 mu a^2: 0.02 apart to find the first flat
stage, then again from 0.04 below it in stages 0.0025 apart. The brackets come from the fine
stages only, both stages of a bracket relaxed (\`tools/relaxed_thresholds.sh\`). For K = 1000 mu
the strip grown at K = 30 mu is unloaded with K = 1000 mu from its first stage on; it checks
the method against the incompressible 0.647.

| K / mu | h / a | nodes | lambda* (U/U_ref = 1) | unfolding | fine stages relaxed | seconds (2 threads) |
| --- | --- | --- | --- | --- | --- | --- |
$table
Straight-line fits of the unfolding (bracket midpoints) against a / h, extrapolated to
a / h = 0, through the finest two and the finest three resolutions:

| K / mu | finest two | finest three |
| --- | --- | --- |
$extrap
![Unfolding against a / h](tpoint/thresholds.png)

The table is also in [tpoint/thresholds.csv](tpoint/thresholds.csv).
EOF
echo "tpoint study: wrote $DOC" >&2
