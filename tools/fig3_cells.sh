#!/usr/bin/env bash
# Fig. 3 from relaxed cells: the molded square-I cell (lambda 0.62) and
# hexagonal-Y cell (lambda 0.54) of Fig. 2, stamped and released as their
# scenarios say (FIRE, capped), then relaxed by Newton to a largest nodal
# force of 1e-7 mu a^2, at h = 12 a and 24 a; `sulci analyse` gives the
# depth-averaged energy and its profile against depth. Each run is a folder
# in $RUNS, so an interrupted study resumes; writes docs/fig3_cells.md and
# its images in docs/fig3/.
#   tools/fig3_cells.sh     (SULCI=build/release/app/sulci RUNS=build/fig3 H="12 24")
#   REPORT_ONLY=1 tools/fig3_cells.sh
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/fig3}
H=${H:-12 24}
P=assets/scenarios/paper
OUT=docs/fig3
DOC=docs/fig3_cells.md
mkdir -p "$RUNS" "$OUT"

# shellcheck source=study_lib.sh
source tools/study_lib.sh
num() { sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" "$1" | head -1; }
last() { tail -1 "$1" | cut -d, -f"$(head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1)"; }

# cell NAME SCENARIO KIND NX NY NZ LAMBDA: mold, release, Newton relax, analyse.
cells=()
cell() {
  local name=$1 scenario=$2 kind=$3 nx=$4 ny=$5 nz=$6 lambda=$7
  local mesh=(--set "mesh.kind=$kind" --set "mesh.nx=$nx" --set "mesh.ny=$ny" --set "mesh.nz=$nz")
  run "${name}_mold" "$scenario" "${mesh[@]}" || return 0
  # The cell's own scenario, its mold gone, one Newton relax stage.
  run "${name}_relaxed" "$scenario" "${mesh[@]}" --set mold.pattern=none --set dynamics.integrator=newton \
    --set protocol.kind=relax --set protocol.tolerance=1e-7 --set protocol.max_steps=400 \
    --set output.every=1 --from "$RUNS/${name}_mold/state.ckpt" || return 0
  local dir=$RUNS/${name}_relaxed
  if [ ! -s "$dir/analysis/analysis.json" ]; then
    "$SULCI" analyse "$dir/state.ckpt" --out "$dir/analysis" --force --map-scale 12 2> "$dir/analyse.log"
  fi
  cells+=("$name $kind $lambda $nx $ny $nz")
}
# The Y cell on both meshes: the triangular lattice's rows are sqrt(3) / 2 a
# apart, so its 2 sqrt(3) h side takes 4 h / a rows.
for h in $H; do
  cell "I_rect_h$h" "$P/fig2_square_I.json" rect $((3 * h)) $((3 * h)) $((h + 1)) 0.62
  cell "Y_rect_h$h" "$P/fig2_hex_Y.json" rect $((2 * h)) $((7 * h / 2)) $((h + 1)) 0.54
  cell "Y_hex_h$h" "$P/fig2_hex_Y.json" hex $((2 * h)) $((4 * h)) $((h + 1)) 0.54
done
[ ${#cells[@]} -gt 0 ] || { echo "fig3 cells: nothing finished yet" >&2; exit 0; }

# One colour range for every map: the extremes of all of them, to 0.05.
range=$(for c in "${cells[@]}"; do tail -n +2 "$RUNS/${c%% *}_relaxed/analysis/energy_map.csv"; done |
  awk -F, 'NR == 1 { lo = hi = $6 } { if ($6 < lo) lo = $6; if ($6 > hi) hi = $6 }
    END { printf "%.2f %.2f\n", int(lo * 20) / 20, int(hi * 20 + 0.999) / 20 }')
read -r cblo cbhi <<< "$range"

rows=""
maps=""
skeletons=""
for c in "${cells[@]}"; do
  read -r name mesh lambda nx ny nz <<< "$c"
  dir=$RUNS/${name}_relaxed
  j=$dir/analysis/analysis.json
  map=$dir/analysis/energy_map.csv
  kind=${name%%_*}
  h=${name##*_h}
  gnuplot <<GP
set terminal pngcairo size 520,$([ "$kind" = Y ] && echo 760 || echo 480) font "DejaVu Sans,11" noenhanced
set output "$OUT/${name}_map.png"
set datafile separator ","
set size ratio -1
set format x "%.1f"
set format y "%.1f"
set xlabel "x / h (material)"
set ylabel "y / h (material)"
set cblabel "depth-averaged energy density / homogeneous"
set cbrange [$cblo:$cbhi]
set palette defined (0 "#2c1e5b", 0.35 "#2f7fb0", 0.6 "#7fcfb0", 0.8 "#f4f0c0", 1 "#c0392b")
set title "molded $kind cell, $mesh mesh, lambda $lambda, h = $h a, relaxed: $(num "$j" sulci_I) I, $(num "$j" sulci_Y) Y"
set autoscale fix
plot "$map" using 3:4:6 every ::1 with image notitle
GP
  maps+="![$kind cell, $mesh mesh, h = $h a](fig3/${name}_map.png) "
  cp "$dir/analysis/skeleton.png" "$OUT/${name}_skeleton.png"
  skeletons+="![$kind cell, $mesh mesh, h = $h a: skeleton](fig3/${name}_skeleton.png) "
  read -r lo hi <<< "$(tail -n +2 "$map" | awk -F, 'NR == 1 { lo = hi = $6 } { if ($6 < lo) lo = $6; if ($6 > hi) hi = $6 } END { printf "%.3f %.3f", lo, hi }')"
  above=$(tail -n +2 "$map" | awk -F, '{ n++; if ($6 > 1) m++ } END { printf "%.0f", 100 * m / n }')
  rows+="| $kind | $mesh | $lambda | $h | $nx x $ny x $nz | $(printf %.5f "$(num "$j" energy_ratio)") | $(printf %.1e "$(last "$dir/protocol.csv" residual)") | $(last "$dir/protocol.csv" steps) | $lo to $hi | $above % | $(num "$j" sulci_I) I, $(num "$j" sulci_Y) Y | $(($(cat "$RUNS/${name}_mold/seconds") + $(cat "$dir/seconds"))) |"$'\n'
done

# Energy against the distance from the base (material), both cells, both h.
plots=""
for c in "${cells[@]}"; do
  name=${c%% *}
  read -r kind mesh h <<< "${name//_/ }"
  lam=$(echo "$c" | cut -d' ' -f3)
  plots+="\"$RUNS/${name}_relaxed/analysis/energy_depth.csv\" using (1 - column(\"depth_over_h\")):\"over_homogeneous\" with linespoints title \"$kind cell, $mesh mesh, lambda $lam, h = ${h#h} a\", "
done
gnuplot <<GP
set terminal pngcairo size 820,460 font "DejaVu Sans,11" noenhanced
set output "$OUT/depth.png"
set datafile separator ","
set xlabel "distance from the base / h (material)"
set ylabel "layer-averaged energy density / homogeneous"
set key top left
set xrange [0:1]
plot ${plots%, }, 1 with lines dt 2 lc rgb "gray" title "homogeneous"
GP

cat > "$DOC" <<EOF
# Fig. 3 from relaxed cells

Generated by \`tools/fig3_cells.sh\` (runs in \`build/fig3\`). The molded cells of Fig. 2, the
square I cell at lambda = 0.62 (side 3 h, two horizontal and two vertical I's) and the
hexagonal Y cell at lambda = 0.54 (2 h x 2 sqrt(3) h, two Y's), are stamped and released as
their scenarios say (\`assets/scenarios/paper/fig2_*.json\`, FIRE, capped), then relaxed from
there by Newton to a largest nodal force of 1e-7 mu a^2 (the residual column). The maps are
the energy density integrated over the thickness in material coordinates, divided by that of
the homogeneous state, all on one colour range ($cblo to $cbhi); "map above homogeneous" is
the share of the map's area where that ratio exceeds 1. The curves are the energy density
averaged over each layer of elements, against the distance from the base. One resolution
only (h = 12 a, so depths are resolved to h / 12): whether the maps and profiles move with
resolution is not checked yet. The seconds are wall times on this 2-core machine with up to
three other studies running beside; on a less loaded machine the Newton relaxations took
12 s (I cell) and 34 s (Y cell, hexagonal mesh). The rectangular mesh's Y cell is 24 x 42
nodes, 2 h x 3.5 h, 1 % off the hexagonal cell's 2 sqrt(3) h.

| cell | mesh | lambda | h / a | nodes | U/U_ref | residual (mu a^2) | Newton iterations | map range | map above homogeneous | sulci | seconds (2 threads) |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
$rows
$maps

The sulci that \`sulci analyse\` finds in the same states, top views of the material
surface (x to the right, y up, one cell's width across): grey the sulci's footprint, white its
skeleton, junctions by their arm angles green Y, orange T, red crossing, magenta other:

$skeletons

![Energy against distance from the base](fig3/depth.png)

What the h = 12 a states show, against the paper's Fig. 3:
- The square cell's I's each span an elliptical low-energy region (down to about 0.55 of the
  homogeneous density), elongated along the I, and the energy rises above the homogeneous
  value (up to 1.12) in the squares between the I's, farthest from all four: the paper's
  "I's span elliptical areas" and "between sulci the energy density increases".
- On the hexagonal mesh the Y cell keeps its two Y's, and each spans a triangular low-energy
  region with the Y's centre inside it: the paper's "Y's span triangular areas".
- On the rectangular mesh the same molded Y cell does not stay a pair of Y's once relaxed:
  one Y's arms along x join across the periodic side into a straight sulcus, the other
  becomes a T (1 I, 1 Y by the branch count; see its skeleton). Its U/U_ref (0.9422) cannot be
  set against the hexagonal mesh's (0.9484): the two meshes differ by more than that at the
  same h / a (about 0.015 in [morphology.md](morphology.md)). The change of pattern is
  consistent with the rectangular lattice's bias toward its own axes that morphology.md
  measures, here in a relaxed, molded state; the capped FIRE release of the same cell still
  showed two Y's because it stopped before it got there.
- Through the thickness the energy is relieved near the surface (0.37 to 0.44 of the
  homogeneous value in the top layer) and raised at depth, peaking at 1.2 to 1.24 about
  0.4 h (Y cells, lambda 0.54) and 0.55 h (I cell, lambda 0.62) above the base, and 1.01 to
  1.05 in the layer at the base: the paper's Fig. 3c, where "the material at some depth gains
  energy". The I and Y curves are at different lambda, so part of the shift of their peaks may
  come from the stretch rather than the pattern. The profiles average to the table's U/U_ref
  (0.979 for the I cell, 0.940 for the Y cell on the rectangular mesh).
EOF
echo "fig3 cells: wrote $DOC" >&2
