#!/usr/bin/env bash
# Fig. 2c from relaxed cells at one lattice spacing: the molded square-I cell
# (rectangular mesh) and hexagonal-Y cell (hexagonal mesh, whose Y's the
# rectangular lattice at h = 12 a turns into T's once relaxed) scanned over
# their side with `sulci scan --fixed-spacing` (a = h / 12 for every side),
# each cell stamped by the damped dynamics and released by Newton to a
# largest nodal force of 1e-7 mu a^2; the free layer is the relaxed study's
# 3 h x 3 h layer at the same a and h. Each scan is a folder in $RUNS, kept
# when it finished, so an interrupted study resumes; writes
# docs/fig2c_relaxed.md, docs/fig2c/fig2c.csv and its plot.
#   tools/fig2c_study.sh    (SULCI=build/release/app/sulci RUNS=build/fig2c
#                            LAMBDAS="0.54 0.58 0.60 0.62 0.64 0.66")
#   REPORT_ONLY=1 tools/fig2c_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/fig2c}
FREE=${FREE:-build/reproduction}
LAMBDAS=${LAMBDAS:-0.54 0.58 0.60 0.62 0.64 0.66}
I_SIDES=${I_SIDES:-2.5:4.5:0.5}
Y_SIDES=${Y_SIDES:-1.5:3:0.5}
P=assets/scenarios/paper
OUT=docs/fig2c
DOC=docs/fig2c_relaxed.md
mkdir -p "$RUNS" "$OUT"
RELEASE=(--set dynamics.integrator=damped --set protocol.release_integrator=newton
  --set protocol.tolerance=1e-7 --set protocol.max_steps=400)

# scan NAME SCENARIO SIDES ARGS...: a finished scan (its "seconds") is kept.
scan() {
  local name=$1 scenario=$2 sides=$3 dir=$RUNS/$1
  shift 3
  [ -f "$dir/seconds" ] && return 0
  [ -n "${REPORT_ONLY:-}" ] && return 1
  echo "fig2c study: $name" >&2
  local start
  start=$(date +%s)
  "$SULCI" scan "$scenario" --sides "$sides" --fixed-spacing --out "$dir" --force "$@" \
    2> "$dir.log" || return 1
  echo $(($(date +%s) - start)) > "$dir/seconds"
}
# best DIR I Y: "side U/U_ref fitted kept" over the cells that kept the molded
# pattern (I I's and Y Y's) and ended relaxed (residual within 1e-7): the lowest, or the vertex of the parabola through
# it and its two neighbouring sides when both kept it too and the fit is
# trusted (as sulci scan's: no vertex below the lowest by more than the
# smaller rise); kept is "K of N" cells.
best() {
  awk -F, -v wi="$2" -v wy="$3" '
    NR > 1 { n++; s[n] = $1; u[n] = $4; ok[n] = ($9 == wi && $10 == wy && $7 <= 1e-7); if (ok[n]) k++ }
    END {
      lo = 0
      for (i = 1; i <= n; i++) if (ok[i] && (lo == 0 || u[i] < u[lo])) lo = i
      if (lo == 0) { printf "- - no %d of %d\n", k, n; exit }
      x = s[lo]; y = u[lo]; fit = "no"
      if (lo > 1 && lo < n && ok[lo - 1] && ok[lo + 1]) {
        x0 = s[lo - 1]; y0 = u[lo - 1]; x1 = s[lo]; y1 = u[lo]; x2 = s[lo + 1]; y2 = u[lo + 1]
        d01 = (y1 - y0) / (x1 - x0); d12 = (y2 - y1) / (x2 - x1); c = (d12 - d01) / (x2 - x0)
        if (c > 0) {
          xv = 0.5 * (x0 + x1) - d01 / (2 * c); yv = y0 + d01 * (xv - x0) + c * (xv - x0) * (xv - x1)
          r = (y0 - y1 < y2 - y1) ? y0 - y1 : y2 - y1
          if (yv >= y1 - r && xv >= x0 && xv <= x2) { x = xv; y = yv; fit = "yes" }
        }
      }
      printf "%.3f %.6f %s %d of %d\n", x, y, fit, k, n
    }' "$1/scan.csv"
}
# sides_relaxed DIR: "relaxed of rows" (the release residual within 1e-7).
sides_relaxed() {
  awk -F, 'NR > 1 { n++; if ($7 <= 1e-7) r++ } END { printf "%d of %d", r, n }' "$1/scan.csv"
}
# free LAMBDA: U/U_ref of the free h = 12 a layer (3 h x 3 h) at LAMBDA where
# that stage ended relaxed: from the relaxed branch (docs/relaxed_branch/,
# tools/relaxed_branch_study.sh), else from the relaxed study's runs.
free() {
  local f b=docs/relaxed_branch/branch.csv
  if [ -f "$b" ] && awk -F, -v want="$1" 'NR > 1 && $1 == "rect" && $2 == 12 &&
      ($4 - want < 1e-6 && want - $4 < 1e-6) && $7 == 1 { printf "%.5f\n", $5; found = 1; exit }
      END { exit !found }' "$b"; then
    return 0
  fi
  for f in "$FREE/relaxed_h12_fine/protocol.csv" "$FREE/relaxed_h12_coarse/protocol.csv"; do
    [ -f "$f" ] || continue
    awk -F, -v want="$1" 'NR > 1 && ($4 - want < 1e-6 && want - $4 < 1e-6) {
      if ($17 == 1) printf "%.5f\n", $7; else print "capped"; found = 1; exit }
      END { exit !found }' "$f" && return 0
  done
  echo "-"
}

csv=$OUT/fig2c.csv
echo "lambda,I_side,I_ratio,I_interior,Y_side,Y_ratio,Y_interior,free_ratio" > "$csv"
rows=""
for l in $LAMBDAS; do
  stretch=(--set "load.lambda_x=$l" --set "load.lambda_y=$l")
  scan "I_$l" "$P/fig2_square_I.json" "$I_SIDES" "${stretch[@]}" "${RELEASE[@]}" || continue
  scan "Y_$l" "$P/fig2_hex_Y.json" "$Y_SIDES" --set mesh.kind=hex --set mesh.ny=48 "${stretch[@]}" \
    "${RELEASE[@]}" || continue
  read -r is ir ii ik <<< "$(best "$RUNS/I_$l" 4 0)"
  read -r ys yr yi yk <<< "$(best "$RUNS/Y_$l" 0 2)"
  fr=$(free "$l")
  echo "$l,$is,$ir,$ii,$ys,$yr,$yi,$fr" >> "$csv"
  lower=$(awk -v a="$ir" -v b="$yr" 'BEGIN { if (a == "-" || b == "-") { print "- (no valid cell)"; exit }
    d = a - b; printf "%s by %.1e", d < 0 ? "I" : "Y", d < 0 ? -d : d }')
  rows+="| $l | $ir | $is$([ "$ii" = yes ] || [ "$is" = - ] || echo " (lowest side)") | $(sides_relaxed "$RUNS/I_$l"); kept the pattern and relaxed ${ik} | $yr | $ys$([ "$yi" = yes ] || [ "$ys" = - ] || echo " (lowest side)") | $(sides_relaxed "$RUNS/Y_$l"); kept the pattern and relaxed ${yk} | $lower | $fr | $(($(cat "$RUNS/I_$l/seconds") + $(cat "$RUNS/Y_$l/seconds"))) |"$'\n'
done

gnuplot <<GP
set terminal pngcairo size 820,460 font "DejaVu Sans,11" noenhanced
set output "$OUT/fig2c.png"
set datafile separator ","
set datafile missing "-"
set xlabel "lambda"
set ylabel "U / U_ref at the best side"
set key top left
plot "$csv" using 1:3 with linespoints pt 5 title "square I cell (rect mesh)", \
     "" using 1:6 with linespoints pt 7 title "hexagonal Y cell (hex mesh)", \
     "" using 1:(strcol(8) eq "capped" ? NaN : column(8)) with linespoints pt 9 title "free layer, 3 h x 3 h (relaxed stages only)"
GP

cat > "$DOC" <<EOF
# Fig. 2c from relaxed cells at one lattice spacing

Generated by \`tools/fig2c_study.sh\` (scans in \`build/fig2c\`). Each point is a
\`sulci scan --fixed-spacing\` of a molded cell at fixed stretch: the square-I cell
(\`fig2_square_I.json\`, rectangular mesh) over a_s = $I_SIDES h and the hexagonal-Y cell
(\`fig2_hex_Y.json\` on the hexagonal prism mesh) over a_h = $Y_SIDES h (from:to:step), every cell at h = 12 a
with the in-plane spacing of its scenario (a = h / 12; node counts grow with the side). Each
cell is pressed by the damped dynamics for 1500 steps and released by Newton to a largest nodal
force of 1e-7 mu a^2 (\`protocol.release_integrator = "newton"\`). Only cells that kept the
molded pattern and ended relaxed count (4 I's in the square cell, 2 Y's in the hexagonal one: a
small square cell may relax into 2 parallel I's, a hexagonal one into I's; a cell whose release
stopped at its cap of 400 Newton iterations is no result, whatever its pattern); the
best side is the vertex of the parabola through the lowest such cell and its two neighbours
when they kept it too, else the lowest such cell.

The free layer is a 3 h x 3 h layer at the same a and h, sulcified from noise at 0.54 and
relaxed by Newton there and at every 0.01 up to 0.61 ([relaxed_branch.md](relaxed_branch.md));
where that branch has no stage (0.62), the relaxed study's layer
([relaxed_resolution.md](relaxed_resolution.md)), whose stages below 0.64 stopped at their caps,
so that only relaxed stages are compared. That free layer is a small periodic box (the paper's
is about 10 h) holding 2 I's and no Y at every stage; it cannot take the square I cell's best
period (4.3 to 4.5 h), so a gap between the two may come from the box as much as from the
order of the pattern. The comparison is one lambda, one resolution and one box: the free
layer alone moves by 0.013 at 0.58 between h = 8 and 12 a, three times the gap below, and the
sign of the gap is not tested against h or the box.

The relaxation's own drift: the same square cell at 0.62 and h = 12 a relaxed by Newton from
the FIRE-released state and by Newton through the whole protocol ended 2.4e-5 apart in U/U_ref
(0.979583 and 0.979559), two nearby minima; energy differences below about 3e-5 are not read
as an order of the patterns.

| lambda | square I: U/U_ref | a_s / h | cells relaxed | hexagonal Y: U/U_ref | a_h / h | cells relaxed | lower | free layer U/U_ref | seconds (1 thread, another job beside it) |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
$rows
$(awk -F, 'NR > 1 && $3 != "-" && $8 ~ /^[0-9.]+$/ { d = $8 - $3
  printf "At %s the square-I cell at its best side lies %s the free layer by %.4f in U/U_ref (%s against %s), %s.\n", $1, (d > 0 ? "below" : "above"), (d > 0 ? d : -d), $3, $8, (d * d > 9e-10 ? "more than the drift of 3e-5 (one lambda, one resolution, one 3 h box)" : "within the drift: no order") }' "$csv")

![Fig. 2c, relaxed](fig2c/fig2c.png)

The table is also in [fig2c/fig2c.csv](fig2c/fig2c.csv).
EOF
echo "fig2c study: wrote $DOC" >&2
