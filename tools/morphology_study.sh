#!/usr/bin/env bash
# Morphology against resolution on both meshes: a layer of about 4h x 4h
# grown at lambda = 0.54 from noise 0.1 a by the damped dynamics (500 h/a
# steps), then `sulci analyse`d. Each run is a folder in $RUNS, kept when it
# finished, so an interrupted study resumes; writes docs/morphology.md, its
# table docs/morphology/morphology.csv and the skeleton images beside it.
#   tools/morphology_study.sh     (SULCI=build/release/app/sulci RUNS=build/morphology
#                                  H="8 12 16 24")
#   REPORT_ONLY=1 tools/morphology_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/morphology}
H=${H:-8 12 16 24}
OUT=docs/morphology
DOC=docs/morphology.md
mkdir -p "$RUNS" "$OUT"

# grow NAME KIND NX NY NZ STEPS
grow() {
  local name=$1 kind=$2 nx=$3 ny=$4 nz=$5 steps=$6 dir=$RUNS/$1
  if [ ! -s "$dir/analysis/analysis.json" ] && [ -z "${REPORT_ONLY:-}" ]; then
    echo "morphology study: $name" >&2
    local scenario=$RUNS/$name.json
    cat > "$scenario" <<JSON
{ "mesh": {"kind": "$kind", "nx": $nx, "ny": $ny, "nz": $nz},
  "load": {"lambda_x": 0.54, "lambda_y": 0.54},
  "perturbation": {"amplitude": 0.1, "seed": 1},
  "run": {"steps": $steps}, "output": {"every": 500} }
JSON
    # A run cut short resumes; a finished one is only analysed.
    if [ "$(cat "$dir/status.txt" 2>/dev/null)" = finished ]; then
      :
    elif [ -s "$dir/state.ckpt" ]; then
      "$SULCI" resume "$dir" --quiet
    else
      "$SULCI" run "$scenario" --out "$dir" --force --quiet
    fi
    # About 384 pixels across, whatever the lattice.
    "$SULCI" analyse "$dir/state.ckpt" --out "$dir/analysis" --force \
      --map-scale $(( (384 + nx - 1) / nx )) 2> "$dir/analyse.log"
  fi
  [ -s "$dir/analysis/skeleton.png" ] && cp "$dir/analysis/skeleton.png" "$OUT/$name.png"
  return 0
}

for h in $H; do
  grow rect_h$h rect $((4 * h)) $((4 * h)) $((h + 1)) $((500 * h))
  # The triangular lattice's columns: a multiple of 6 near 4h, rows near 4h / (sqrt(3) / 2).
  nx=$(( (4 * h + 3) / 6 * 6 ))
  ny=$(awk -v h="$h" 'BEGIN { n = int(4 * h / 0.8660254 + 0.5); print n + n % 2 }')
  grow hex_h$h hex "$nx" "$ny" $((h + 1)) $((500 * h))
done

# One row per finished run.
num() { sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" "$1" | head -1; }
{
  echo "mesh,h_over_a,nx,ny,nz,steps,energy_ratio,I,Y,networks,junctions,Y_by_angles,T,crossings,other,axis_share,Y_nearest_over_h,Y_psi6,directions"
  for f in "$RUNS"/*/analysis/analysis.json; do
    [ -e "$f" ] || continue
    name=$(basename "$(dirname "$(dirname "$f")")")
    s=$RUNS/$name.json
    mesh=${name%%_*} h=${name#*_h}
    read -r nx ny nz < <(sed -n 's/.*"nx": \([0-9]*\), "ny": \([0-9]*\), "nz": \([0-9]*\).*/\1 \2 \3/p' "$s")
    dirs=$(sed -n 's/.*"directions_15deg_from_x": \[\([^]]*\)\].*/\1/p' "$f" | tr -d ' ' | tr ',' ' ')
    echo "$mesh,$h,$nx,$ny,$nz,$(num "$f" step),$(num "$f" energy_ratio),$(num "$f" sulci_I),$(num "$f" sulci_Y),$(num "$f" networks),$(num "$f" junctions),$(num "$f" Y),$(num "$f" T),$(num "$f" crossings),$(num "$f" other),$(num "$f" axis_share),$(num "$f" Y_nearest_over_h),$(num "$f" Y_psi6),$dirs"
  done
} > "$OUT/morphology.csv"

{
  echo "# Morphology against resolution, on both meshes"
  echo
  echo "Written by \`tools/morphology_study.sh\` (the table in [morphology/morphology.csv](morphology/morphology.csv))."
  echo "Each layer, about 4h x 4h, grows at lambda = 0.54 from noise 0.1 a (seed 1) by the damped"
  echo "dynamics for 500 h/a steps (the time step is 0.1 a / sqrt(K), so about the same time in"
  echo "units of h at every resolution; the damping per node is not scaled, so the finer runs may"
  echo "be less evolved); the state at the end is analysed by \`sulci analyse\`"
  echo "(\`sim/analysis/sulcus_morphology.h\`). These states are grown, not relaxed, unlike the"
  echo "paper's Fig. 1a, which is relaxed before it is shown."
  echo "Counts: the sulcus analysis's I's, Y's (junctions on trees) and networks; then every"
  echo "junction by the angles between its arms: Y (all three within 120 +- 25 degrees), T (the"
  echo "widest at least 150), crossing (four arms), other. Axis share: the share of the skeleton's"
  echo "directions within 15 degrees of the x or y axis (a third when spread evenly; the"
  echo "rectangular lattice's bias shows as more). psi_6: the Y centres' mean local six-fold bond"
  echo "order (1 on a triangular lattice); nearest: their mean nearest-neighbour distance in h."
  echo
  echo "| mesh | h / a | nodes | U/U_ref | I | Y | networks | Y / T / crossing / other by angles | axis share | Y nearest (h) | psi_6 | skeleton |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  tail -n +2 "$OUT/morphology.csv" | sort -t, -k1,1 -k2,2n | while IFS=, read -r mesh h nx ny nz steps u i y n j yy t c o share near psi dirs; do
    u=$(printf "%.4f" "$u")
    [ "$yy" -ge 7 ] && [ -n "$psi" ] || psi="- (under 7 Y's)"
    [ "$near" != 0.0000 ] || near="-"
    echo "| $mesh | $h | $nx x $ny x $nz | $u | $i | $y | $n | $yy / $t / $c / $o | $share | $near | $psi | [png](morphology/${mesh}_h$h.png) |"
  done
  echo
  rows() { tail -n +2 "$OUT/morphology.csv" | sort -t, -k1,1 -k2,2n; }
  share() { awk -F, -v m="$1" '$1 == m { printf "%s%s at %s a", sep, $16, $2; sep = ", " }' <(rows); }
  ys() { awk -F, -v m="$1" '$1 == m { printf "%s%d of %d at %s a", sep, $12, $12 + $13 + $14 + $15, $2; sep = ", " }' <(rows); }
  echo "The rectangular lattice's bias, as the share of directions within 15 degrees of an axis:"
  echo "$(share rect) (a third is no bias). On the hexagonal mesh: $(share hex). Junctions that"
  echo "are Y's by their angles, of all junctions: rectangular $(ys rect); hexagonal $(ys hex)."
  finest() { awk -F, -v m="$1" '$1 == m { h = $2; y = $12; n = $12 + $13 + $14 + $15; p = $18 } END { print h, y, n, p }' <(rows); }
  read -r hh hy hn hp < <(finest hex)
  read -r rh ry rn _ < <(finest rect)
  echo "The rectangular lattice's bias fades as h / a grows. The axis share is measured against the"
  echo "rectangular lattice's axes only, and on the hexagonal mesh it scatters (0.19 to 0.43) about"
  echo "the third of no bias; the sulci of about ten per run give correlated directions, so the"
  echo "noise of one seed (not measured) may be as large as 0.1. The graph analysis counts most junctions as Y's (junctions"
  echo "on trees), but by their angles most of them are T's (a sulcus ending on another) at the"
  echo "coarser resolutions, on both meshes. At the finest run, the hexagonal mesh at h = $hh a has"
  echo "$hy Y's among its $hn junctions (psi_6 ${hp:--}), the rectangular lattice at h = $rh a $ry of $rn:"
  echo "so on these runs the two meshes do not yet give the same morphology, and Y's (by their"
  echo "angles; whether they are isolated is not measured) dominate at 0.54 only on the hexagonal"
  echo "mesh at its finest resolution. The nearest-neighbour distances and psi_6 rest on 2 to 10"
  echo "Y's; the paper's Y spacing a_h ~ 2 h (Fig. 2) is for a perfect lattice. These are grown"
  echo "states after 500 h/a steps, one seed each, not relaxed ones: the counts are small and"
  echo "noisy, and the junctions may still be settling. More seeds, relaxed states and h = 32 a"
  echo "would make the answer firm."
  echo
  echo "Directions (15-degree bins from the x axis, 0 to 180 degrees):"
  echo
  echo "| mesh | h / a | 0 | 15 | 30 | 45 | 60 | 75 | 90 | 105 | 120 | 135 | 150 | 165 |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  tail -n +2 "$OUT/morphology.csv" | sort -t, -k1,1 -k2,2n | while IFS=, read -r mesh h _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ dirs; do
    echo "| $mesh | $h | $(echo "$dirs" | sed 's/ / | /g') |"
  done
} > "$DOC"
echo "morphology study: wrote $DOC and $OUT/morphology.csv"
