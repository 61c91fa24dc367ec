#!/usr/bin/env bash
# The flat layer's linear threshold (the discrete Biot point) against
# resolution, bulk modulus and loading path, from `sulci stability`
# (sim/analysis/flat_stability.h). Each case is one JSON in $RUNS, kept
# when present, so an interrupted study resumes; writes docs/biot_point.md
# and its table docs/biot/thresholds.csv.
#   tools/biot_study.sh        (SULCI=build/release/app/sulci RUNS=build/biot)
#   REPORT_ONLY=1 tools/biot_study.sh    (the page from the cases done so far)
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/biot}
OUT=docs/biot
DOC=docs/biot_point.md
mkdir -p "$RUNS" "$OUT"

# case NAME NX NZ RATIO K [WAVE]: one threshold, bracketed to 1e-4 in lambda_x.
case_() {
  local name=$1 nx=$2 nz=$3 ratio=$4 K=$5 wave=${6:-}
  [ -s "$RUNS/$name.json" ] && return 0
  [ -n "${REPORT_ONLY:-}" ] && return 0
  local scenario=$RUNS/$name.scenario.json
  echo "{\"mesh\": {\"nx\": $nx, \"ny\": $nx, \"nz\": $nz}, \"material\": {\"K\": $K}}" > "$scenario"
  echo "biot study: $name" >&2
  "$SULCI" stability "$scenario" --ratio "$ratio" --tolerance 1e-4 ${wave:+--wave "$wave"} \
    > "$RUNS/$name.tmp"
  mv "$RUNS/$name.tmp" "$RUNS/$name.json"
}

# The layer in a 4h x 4h box, h = (nz - 1) a: every wave of the box.
for h in 4 8 12 16 24 32; do
  case_ box_iso_h${h}_K30 $((4 * h)) $((h + 1)) 1 30
  case_ box_ps_h${h}_K30 $((4 * h)) $((h + 1)) 0 30
done
# The 3h x 3h box of the cycle's runs (docs/reproduction.md's flat-layer table).
case_ box3_iso_h12_K30 36 13 1 30
for K in 2 5 1000; do
  for h in 8 16; do
    case_ box_iso_h${h}_K$K $((4 * h)) $((h + 1)) 1 "$K"
    case_ box_ps_h${h}_K$K $((4 * h)) $((h + 1)) 0 "$K"
  done
done
# The half-space at wavelength L a: wave (1, 0) of an L-column box over a
# layer 2 L deep (at L = 16, depths L, 2 L and 4 L give 0.63582, 0.63616, 0.63616).
for K in 30 2 5 1000; do
  for L in 8 16 32 64; do
    case_ half_iso_L${L}_K$K "$L" $((2 * L + 1)) 1 "$K" 1,0
    case_ half_ps_L${L}_K$K "$L" $((2 * L + 1)) 0 "$K" 1,0
  done
done
for K in 30 1000; do
  case_ half_iso_L128_K$K 128 257 1 "$K" 1,0
  case_ half_ps_L128_K$K 128 257 0 "$K" 1,0
done

# The table: one row per case done.
num() { sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" "$1" | head -1; }
{
  echo "kind,path,K,resolution,nx,nz,stable_lambda_x,unstable_lambda_x,stable_lxsqrtly,unstable_lxsqrtly,waves_x,waves_y,seconds"
  for f in "$RUNS"/box_*.json "$RUNS"/box3_*.json "$RUNS"/half_*.json; do
    [ -e "$f" ] || continue
    case $f in *.scenario.json) continue ;; esac
    name=$(basename "$f" .json)
    IFS=_ read -r kind path res K <<< "$name"
    mesh=$(sed -n 's/.*"mesh": \[\([0-9]*\), [0-9]*, \([0-9]*\)\].*/\1,\2/p' "$f")
    echo "$kind,$path,${K#K},${res#[hL]},$mesh,$(num "$f" stable_lambda_x),$(num "$f" unstable_lambda_x),$(num "$f" stable_lambda_x_sqrt_lambda_y),$(num "$f" unstable_lambda_x_sqrt_lambda_y),$(num "$f" waves_x),$(num "$f" waves_y),$(num "$f" seconds)"
  done
} > "$OUT/thresholds.csv"

# row KIND PATH K RES: "lambda_x lambda_x sqrt(lambda_y) mode seconds" (bracket mid-points).
row() {
  awk -F, -v k="$1" -v p="$2" -v K="$3" -v r="$4" '$1 == k && $2 == p && $3 == K && $4 == r {
    printf "%.4f %.4f (%d,%d) %.1f\n", ($7 + $8) / 2, ($9 + $10) / 2, $11, $12, $13 }' "$OUT/thresholds.csv"
}
# extrapolate KIND PATH K RES1 RES2 RES3 COLUMN: the quadratic in a/res
# through the three points, at a/res = 0 (blank when a case is missing).
extrapolate() {
  awk -F, -v k="$1" -v p="$2" -v K="$3" -v r1="$4" -v r2="$5" -v r3="$6" -v c="$7" '
    $1 == k && $2 == p && $3 == K { y[$4] = ($c + $(c + 1)) / 2 }
    END {
      if (!(r1 in y) || !(r2 in y) || !(r3 in y)) exit
      x1 = 1 / r1; x2 = 1 / r2; x3 = 1 / r3
      v = y[r1] * x2 * x3 / ((x1 - x2) * (x1 - x3)) + y[r2] * x1 * x3 / ((x2 - x1) * (x2 - x3)) \
        + y[r3] * x1 * x2 / ((x3 - x1) * (x3 - x2))
      printf "%.4f", v }' "$OUT/thresholds.csv"
}
# richardson KIND PATH K RES1 RES2 COLUMN: second-order Richardson from
# resolutions RES1 < RES2 = 2 RES1: y2 + (y2 - y1) / 3.
richardson() {
  awk -F, -v k="$1" -v p="$2" -v K="$3" -v r1="$4" -v r2="$5" -v c="$6" '
    $1 == k && $2 == p && $3 == K { y[$4] = ($c + $(c + 1)) / 2 }
    END { if ((r1 in y) && (r2 in y)) printf "%.4f", y[r2] + (y[r2] - y[r1]) / 3 }' "$OUT/thresholds.csv"
}
cell() { # the lambda_x sqrt(lambda_y) of a case, or "-"
  local r
  r=$(row "$@")
  echo "${r:+$(echo "$r" | cut -d' ' -f2)}"
}

{
  echo "# The flat layer's linear threshold (the discrete Biot point)"
  echo
  echo "Written by \`tools/biot_study.sh\` from \`sulci stability\` (one JSON per case in"
  echo "\`$RUNS\`, the table in [biot/thresholds.csv](biot/thresholds.csv)). Each threshold is the"
  echo "stretch at which the lowest eigenvalue of the flat, homogeneously compressed layer's exact"
  echo "Hessian (elastic energy, no contact: the flat surface touches nothing) crosses zero, found by"
  echo "bisection on lambda_x to 1e-4 with a Cholesky factorisation per wave: the rectangular"
  echo "lattice's 5-tetrahedron split repeats every 2 columns, so the Hessian is reduced by Bloch"
  echo "waves to one dense Hermitian matrix of 12 (nz - 1) rows per wave of the periodic box"
  echo "(\`sim/analysis/flat_stability.h\`; a test checks that the Bloch matrices' eigenvalues are the"
  echo "whole box's dense spectrum to 1e-9). Two loading paths: equal compression (lambda_y ="
  echo "lambda_x) and plane strain (lambda_y = 1). The paper's continuum value is Biot's"
  echo "incompressible half-space, lambda_x sqrt(lambda_y) = 0.544 on every path (lambda = 0.666 for"
  echo "equal compression). Values are bracket mid-points; each column says whether it is lambda,"
  echo "lambda_x or lambda_x sqrt(lambda_y) (the half-space tables: lambda_x sqrt(lambda_y))."
  echo
  echo "## The layer in a 4h x 4h box, every wave of the box (K = 30 mu)"
  echo
  echo "| h / a | nodes | equal: lambda | equal: lambda^1.5 | lowest wave | plane strain: lambda_x | lowest wave | seconds (equal, 2 threads) |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for h in 4 8 12 16 24 32; do
    read -r li yi mi si < <(row box iso 30 "$h"; echo "- - - -") || true
    read -r lp _ mp _ < <(row box ps 30 "$h"; echo "- - - -") || true
    echo "| $h | $((4 * h)) x $((4 * h)) x $((h + 1)) | $li | $yi | $mi | $lp | $mp | $si |"
  done
  echo
  ei=$(extrapolate box iso 30 16 24 32 9)
  ep=$(extrapolate box ps 30 16 24 32 9)
  echo "(Wall seconds on this 2-core machine; h = 32 a ran beside other studies.)"
  echo
  echo "The threshold climbs toward the continuum from the stable side: the coarse lattice is"
  echo "stiffer than the continuum at the short waves, and the clamped base holds back the long"
  echo "ones (the lowest wave fits 2 to 4 times in the box: wavelengths of h to 2 h). A quadratic in a/h"
  echo "through the three finest points gives ${ei:-(not yet run)} for equal compression (h = 16, 24, 32 a)"
  echo "and ${ep:-(not yet run)} for plane strain (h = 16, 24, 32 a). The lowest wave changes with"
  echo "h, so the sequence is not smooth: the two paths' estimates differ by 0.017, and the box study"
  echo "alone fixes the continuum value no better than that. The half-space below does better."
  echo
  echo "## The half-space at one wavelength (wave (1, 0) of an L a wide box, 2 L a deep)"
  echo
  echo "| L / a | equal, K = 2 | 5 | 30 | 1000 | plane strain, K = 2 | 5 | 30 | 1000 |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for L in 8 16 32 64 128; do
    line="| $L |"
    for p in iso ps; do
      for K in 2 5 30 1000; do
        v=$(cell half "$p" "$K" "$L")
        line="$line ${v:--} |"
      done
    done
    echo "$line"
  done
  echo
  echo "Extrapolated to L / a -> infinity two ways: a quadratic in a / L through the three finest"
  echo "wavelengths run (32, 64, 128 a where run, else 16, 32, 64 a), and second-order Richardson"
  echo "from the two finest, y(2L) + (y(2L) - y(L)) / 3:"
  echo
  echo "| K / mu | equal: quadratic | equal: Richardson | plane strain: quadratic | plane strain: Richardson |"
  echo "| --- | --- | --- | --- | --- |"
  for K in 2 5 30 1000; do
    qi=$(extrapolate half iso "$K" 32 64 128 9)
    ri=$(richardson half iso "$K" 64 128 9)
    [ -n "$qi" ] || qi=$(extrapolate half iso "$K" 16 32 64 9)
    [ -n "$ri" ] || ri=$(richardson half iso "$K" 32 64 9)
    qp=$(extrapolate half ps "$K" 32 64 128 9)
    rp=$(richardson half ps "$K" 64 128 9)
    [ -n "$qp" ] || qp=$(extrapolate half ps "$K" 16 32 64 9)
    [ -n "$rp" ] || rp=$(richardson half ps "$K" 32 64 9)
    echo "| $K | ${qi:--} | ${ri:--} | ${qp:--} | ${rp:--} |"
  done
  echo
  # The estimates the text quotes: Richardson from the finest pair run.
  best() { local v; v=$(richardson half "$1" "$2" 64 128 9); [ -n "$v" ] || v=$(richardson half "$1" "$2" 32 64 9); echo "${v:-nan}"; }
  q1000i=$(extrapolate half iso 1000 32 64 128 9) q1000p=$(extrapolate half ps 1000 32 64 128 9)
  r1000i=$(best iso 1000) r1000p=$(best ps 1000) r30i=$(best iso 30) r30p=$(best ps 30)
  di=$(awk -v a="$r30i" -v b="$r1000i" 'BEGIN { printf "%+.4f", a - b }')
  dp=$(awk -v a="$r30p" -v b="$r1000p" 'BEGIN { printf "%+.4f", a - b }')
  echo "For K = 2 to 30 mu the successive differences fall by about 4 per halving of a / L"
  echo "(second order), and the two estimates agree to about 0.001. At K = 1000 mu linear"
  echo "tetrahedra lock (the volume constraint stiffens them): the coarse values lie far below and"
  echo "the differences do not yet fall at a steady rate, so its two estimates differ more"
  echo "(quadratic ${q1000i:-?} and ${q1000p:-?}, Richardson $r1000i and $r1000p for the two paths)."
  echo "It stands for the incompressible limit: Biot's 0.5437 lies within that spread. The"
  echo "compressibility correction asked for, K = 30 mu against K = 1000 mu (Richardson), is $di"
  echo "for equal compression and $dp in plane strain: no larger than K = 1000 mu's own spread, so"
  echo "this lattice computation does not resolve it. At the paper's K the continuum threshold is"
  echo "Biot's 0.544 in lambda_x sqrt(lambda_y) (lambda = 0.666 for equal compression) to within"
  echo "about 0.003; a direct solution of the compressible half-space's determinant would settle"
  echo "the sign. A compressible layer (K = 2 mu, Fig. 5) needs more compression, and there"
  echo "lambda_x sqrt(lambda_y) no longer collapses the paths: about 0.45 for equal compression"
  echo "(Fig. 5's path), 0.53 in plane strain."
  echo
  echo "## Why relaxed loading stays flat until the threshold, and past it"
  echo
  echo "Above the threshold every eigenvalue of the flat state's Hessian is positive: the flat"
  echo "layer is a local minimum of the discrete energy, and a small smooth perturbation relaxes"
  echo "back to it, although beyond the T-point (lambda_x sqrt(lambda_y) = 0.647) a sulcified"
  echo "state has less energy. In the continuum a crease needs no nucleation barrier (the paper,"
  echo "after Hohlfeld and Mahadevan), but only a non-smooth perturbation finds that path; noise"
  echo "on a lattice of finite spacing cannot make the singular fold, so loading stays flat until"
  echo "the lowest eigenvalue turns negative. Past it the flat state is a saddle whose forces"
  echo "still vanish: a stage relaxed to a force tolerance from the flat state ends at once, and"
  echo "under the damped dynamics (damping c = gamma m per node) a mode of Hessian eigenvalue"
  echo "-e is overdamped for e << c^2 / m and grows at the rate e / c. Just past the threshold"
  echo "e is a few 1e-5 mu a (the tables' lowest modes), an e-folding time of about 3e4 time units"
  echo "(units of the scenario's time, the damped dynamics' step being 0.1 a / sqrt(K)), some 1e6"
  echo "steps; well past it, e ~ 1e-2 gives about 100 time units, some 5000 steps."
  b3=$(row box3 iso 30 12 | cut -d' ' -f1)
  echo "The damped runs are consistent with this, qualitatively (the table in"
  echo "[reproduction.md](reproduction.md#where-the-flat-layer-gives-way-on-this-lattice)): in"
  echo "the 36 x 36 x 13 layer, whose computed threshold is lambda = ${b3:-(not yet run)}, noise of"
  echo "0.01 a showed no growth within 8000 damped steps at 0.62 and grew at 0.60 (first seen at"
  echo "step 6500)."
} > "$DOC"
echo "biot study: wrote $DOC and $OUT/thresholds.csv"
