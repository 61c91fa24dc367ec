#!/usr/bin/env bash
# Fig. 4 from relaxed states: for each strain ratio eps_y / eps_x, a periodic
# 3 h x 3 h rectangular layer (K = 30 mu) is grown to sulci at
# lambda_x sqrt(lambda_y) = 0.40 by 500 h / a damped steps from noise of
# 0.1 a, then unloaded along its ratio by Newton stages relaxed to 1e-7 mu a^2
# (tools/study_lib.sh: 0.02 apart in lambda_x to the first flat stage, then
# again from 0.04 below it 0.0025 apart). The paper: "an almost identical
# unfolding threshold lambda_x sqrt(lambda_y) ~ 0.62 for all eps_y/eps_x".
# Resumable: each run is a folder in $RUNS. Writes docs/fig4_relaxed.md,
# docs/fig4_relaxed/thresholds.csv and top views of the relaxed start.
#   tools/fig4_relaxed_study.sh   (SULCI=build/release/app/sulci RUNS=build/fig4_relaxed
#                                  RATIOS="0 0.5 0.85 1" H="8"; REPORT_ONLY=1 writes the page only)
set -euo pipefail
cd "$(dirname "$0")/.."
SULCI=${SULCI:-build/release/app/sulci}
RUNS=${RUNS:-build/fig4_relaxed}
RATIOS=${RATIOS:-0 0.5 0.85 1}
H=${H:-8}
R=assets/scenarios/paper/relaxed
OUT=docs/fig4_relaxed
DOC=docs/fig4_relaxed.md
mkdir -p "$RUNS" "$OUT"
# shellcheck source=study_lib.sh
source tools/study_lib.sh
export LAMBDA_Y_FROM_RATIO=1 # each stage's lambda_y follows from its lambda_x and the ratio

# lambda_x with lambda_x sqrt(1 + r (lambda_x - 1)) = 0.40, by bisection.
start_lambda() {
  awk -v r="$1" 'BEGIN { lo = 0.1; hi = 1
    for (k = 0; k < 60; k++) { m = (lo + hi) / 2; if (m * sqrt(1 + r * (m - 1)) < 0.40) lo = m; else hi = m }
    printf "%.6f\n", (lo + hi) / 2 }'
}
# lambda_x sqrt(lambda_y) of lambda_x on ratio r ("-" stays "-").
combined() {
  if [ "$2" = - ]; then echo -; else awk -v r="$1" -v l="$2" 'BEGIN { printf "%.4f\n", l * sqrt(1 + r * (l - 1)) }'; fi
}

csv=$OUT/thresholds.csv
echo "ratio,h,lambda_x0,lambda_y0,I0,Y0,networks0,relaxed0,star_lo,star_hi,unfold_lo,unfold_hi,star_lo_c,star_hi_c,unfold_lo_c,unfold_hi_c,relaxed,stages,seconds,half_star_hi,half_unfold_hi" > "$csv"
table=""
images=""
missing=""
for h in $H; do
  # shellcheck disable=SC2207
  mesh=($(layer rect "$h"))
  for r in $RATIOS; do
    lx=$(start_lambda "$r")
    ly=$(awk -v r="$r" -v l="$lx" 'BEGIN { printf "%.6f\n", 1 + r * (l - 1) }')
    id=r${r}_h$h
    run "${id}_grow" "$R/grow.json" "${mesh[@]}" --set "load.lambda_x=$lx" --set "load.lambda_y=$ly" \
      --set "run.steps=$((500 * h))" || { missing+=" ratio $r at h = $h a (not grown);"; continue; }
    line=$(bracketed_unloading "$id" "$RUNS/${id}_grow/state.ckpt" "$R/unload_bracketed.json" \
      "${mesh[@]}" --set material.K=30 --set "load.lambda_x=$lx" --set "protocol.strain_ratio=$r")
    [ -n "$line" ] || { missing+=" ratio $r at h = $h a (not finished);"; continue; }
    read -r slo shi ulo uhi rel st <<< "$line"
    # The fine run again at half the tolerance, from the same state.
    hslo=- hshi=- hulo=- huhi=-
    fine=$RUNS/${id}_fine
    if [ -f "$fine/scenario.json" ] && [ -f "$fine/from.txt" ] &&
      run "${id}_half_tol" "$fine/scenario.json" --set protocol.tolerance=5e-8 --from "$(head -1 "$fine/from.txt")"; then
      read -r hslo hshi hulo huhi _ _ <<< "$(tools/relaxed_thresholds.sh "$RUNS/${id}_half_tol/protocol.csv")"
    fi
    coarse=$RUNS/${id}_coarse/protocol.csv
    # The first stage: the grown layer relaxed at lambda_x sqrt(lambda_y) = 0.40.
    first=$(awk -F, -v i="$(csv_column "$coarse" sulci_I)" -v y="$(csv_column "$coarse" sulci_Y)" \
      -v n="$(csv_column "$coarse" networks)" -v k="$(csv_column "$coarse" relaxed)" \
      'NR == 2 { print $i, $y, $n, $k }' "$coarse")
    read -r i0 y0 n0 k0 <<< "$first"
    secs=$(seconds_of "${id}_grow" "${id}_coarse" "${id}_to" "${id}_fine")
    c=("$(combined "$r" "$slo")" "$(combined "$r" "$shi")" "$(combined "$r" "$ulo")" "$(combined "$r" "$uhi")")
    echo "$r,$h,$lx,$ly,$i0,$y0,$n0,$k0,$slo,$shi,$ulo,$uhi,${c[0]},${c[1]},${c[2]},${c[3]},$rel,$st,$secs,$hshi,$huhi" >> "$csv"
    half=$([ "$huhi" = - ] && echo "not run" || echo "$(bracket_text "$hslo" "$hshi"), $(bracket_text "$hulo" "$huhi")")
    table+="| $r | $h | $((3 * h)) x $((3 * h)) x $((h + 1)) | $lx, $ly | $i0, $y0, $n0 ($([ "$k0" = 1 ] && echo relaxed || echo "capped")) | $(bracket_text "$slo" "$shi") | $(bracket_text "${c[0]}" "${c[1]}") | $(bracket_text "$ulo" "$uhi") | $(bracket_text "${c[2]}" "${c[3]}") | $half | $rel of $st | $secs |"$'\n'
    state=$(stage_state "$RUNS/${id}_coarse" "$lx")
    png=$OUT/${id}_start.png
    if [ -n "$state" ] && { [ ! -f "$png" ] || [ "$state" -nt "$png" ]; } && [ -z "${REPORT_ONLY:-}" ]; then
      "$SULCI" render "$state" --out "$png" --view top --width 480 --height 400 > /dev/null
    fi
    [ -f "$png" ] && images+="![ratio $r, h = $h a]($(basename "$OUT")/$(basename "$png")) "
  done
done

# What halving the tolerance changed: any upper end of a bracket.
moved=$(awk -F, 'NR > 1 && $21 != "-" && $21 != "" {
    n++; d = $20 - $10; e = $21 - $12
    if (d * d > 1e-18 || e * e > 1e-18) { m++; list = list sprintf(" ratio %s at h = %s a (the upper end of lambda* by %+.4f, of the unfolding by %+.4f, in lambda_x);", $1, $2, d, e) } }
  END { if (n == 0) printf "No row was run again at half the tolerance."
        else if (m == 0) printf "Of the %d rows run again at half the tolerance, no bracket moved.", n
        else printf "Of the %d rows run again at half the tolerance, %d moved:%s", n, m, list }' "$csv")

# Per ratio, a line in a / h through the unfolding midpoints (lambda_x
# sqrt(lambda_y)) of the two finest resolutions, read at a / h = 0; and per
# resolution, the spread of the unfolding over the ratios.
extrapolated=$(awk -F, 'NR > 1 && $15 != "-" {
    m = ($15 + $16) / 2; w = ($16 - $15) / 2; r = $1; h = $2
    if (!(r in h1) || h > h1[r]) { h0[r] = h1[r]; u0[r] = u1[r]; w0[r] = w1[r]; h1[r] = h; u1[r] = m; w1[r] = w }
    else if (!(r in h0) || h > h0[r]) { h0[r] = h; u0[r] = m; w0[r] = w }
    if (!(h in lo) || m < lo[h]) lo[h] = m
    if (!(h in hi) || m > hi[h]) hi[h] = m
    n[h]++
  }
  END {
    for (r in h1) if (h0[r] != "") {
      x0 = 1 / h0[r]; x1 = 1 / h1[r]; b = (u1[r] - u0[r]) / (x1 - x0)
      # The brackets half-widths carried through the line: at a / h = x the
      # value moves by w1 (x0 - x) / (x0 - x1) + w0 (x1 - x) / (x0 - x1) at most.
      e0 = (w1[r] * x0 + w0[r] * x1) / (x0 - x1)
      x = 1 / 40; e40 = (w1[r] * (x0 - x) + w0[r] * (x1 - x)) / (x0 - x1)
      printf "- ratio %s: %.4f (h = %d a) and %.4f (h = %d a) give %.3f +- %.3f at a / h = 0 and %.3f +- %.3f at the paper'"'"'s 1/40\n", r, u0[r], h0[r], u1[r], h1[r], u1[r] - b * x1, e0, u1[r] + b * (x - x1), e40
    }
    for (h in n) if (n[h] > 1) printf "- h = %d a: the unfolding spans %.4f to %.4f over %d ratios (a spread of %.4f)\n", h, lo[h], hi[h], n[h], hi[h] - lo[h]
  }' "$csv" | sort -V)
# Whether the unfolding rises with the ratio at each resolution.
rising=$(sort -t, -k2,2n -k1,1n "$csv" | awk -F, '$15 != "-" && $1 != "ratio" { m = ($15 + $16) / 2
    if ($2 != h) { if (h != "") out = out sprintf(" h = %s a: %s;", h, up ? "rises with the ratio" : "does not rise monotonically"); h = $2; up = 1; prev = m; next }
    if (m <= prev) up = 0; prev = m }
  END { if (h != "") out = out sprintf(" h = %s a: %s.", h, up ? "rises with the ratio" : "does not rise monotonically"); print out }')

cat > "$DOC" <<EOF
# Fig. 4 from relaxed states: the unfolding against the strain ratio

Generated by \`tools/fig4_relaxed_study.sh\` (runs in \`$RUNS\`). The paper unloads layers
compressed anisotropically, eps_y / eps_x held fixed (eps = lambda - 1), and reports "an almost
identical unfolding threshold lambda_x sqrt(lambda_y) ~ 0.62 for all eps_y/eps_x" at h = 40 a
(0.647 is the plane-strain T-point of an incompressible solid).

How it was computed: for each ratio a periodic 3 h x 3 h rectangular layer of (3 h) x (3 h) x
(h + 1) nodes, K = 30 mu, is grown to sulci at lambda_x sqrt(lambda_y) = 0.40 (lambda_x and
lambda_y in the table) by 500 h / a damped steps from noise of 0.1 a, seed 1
(\`assets/scenarios/paper/relaxed/grow.json\`). It is then unloaded along its ratio by Newton
stages relaxed to a largest nodal force of 1e-7 mu a^2
(\`assets/scenarios/paper/relaxed/unload_bracketed.json\` with \`material.K=30\` and
\`protocol.strain_ratio\`): 0.02 apart in lambda_x to the first flat stage (no sulcus, no
contact), then again from 0.04 below it in stages 0.0025 apart. A bracket is two consecutive
fine stages, both relaxed (\`tools/relaxed_thresholds.sh\`): lambda* where U/U_ref reaches 1,
the unfolding where the last folded stage is followed by a flat one. Each bracket is given in
lambda_x (the ramp's variable) and in lambda_x sqrt(lambda_y), the paper's measure. The
seconds are wall times on this 2-core machine with other jobs beside.

| eps_y / eps_x | h / a | nodes | lambda_x, lambda_y at the start | I, Y, networks at the start | lambda* (lambda_x) | lambda* (lambda_x sqrt(lambda_y)) | unfolding (lambda_x) | unfolding (lambda_x sqrt(lambda_y)) | lambda*, unfolding at tolerance 5e-8 (lambda_x) | fine stages relaxed | seconds |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
${table}
$([ -z "$missing" ] || echo "Not run or not finished:$missing")

Halving the tolerance: the same fine stages from the same state, relaxed to 5e-8 mu a^2.
${moved}

The table is also in [fig4_relaxed/thresholds.csv](fig4_relaxed/thresholds.csv).

Top views of the start, the grown layer at lambda_x sqrt(lambda_y) = 0.40 after its first
Newton stage (relaxed or capped as the table says), ratios as listed, compression strongest
along x:

${images}

The unfolding in lambda_x sqrt(lambda_y), ordered by the ratio:${rising}

The unfolding's midpoints in lambda_x sqrt(lambda_y), against resolution (straight lines
through two points: extrapolations, not converged results):

${extrapolated:-(one resolution only)}

At h = 8 a a sulcus vanishes once it is a few a deep, so every threshold here lies below the
paper's (the resolution study, [relaxed_resolution.md](relaxed_resolution.md), shows the
isotropic one rising with h / a). What this page tests is the paper's statement that the
ratio does not matter: compare the unfolding in lambda_x sqrt(lambda_y) down the column, and
the spread over the ratios at each resolution against the extrapolations above (the +-
comes from the brackets' widths alone). The isotropic threshold of the resolution study
supports a straight line in a / h over this range: its lines through h = 8 and 12 a and
through h = 12 and 16 a reach 0.642 and 0.643 in lambda^1.5 at a / h = 0.

What this page does not settle:
- The step: the stages 0.0025 apart can hold a sulcus past the stages 0.02 apart (ratio 0
  at h = 8 a: flat at 0.48 in the coarse ramp, still folded at 0.4875 in the fine one), so a
  bracket is the fine protocol's, and its true uncertainty is larger than its width.
- The box: 3 h x 3 h, against about 8 to 10 h in the paper. Every ratio starts from the same
  two I-sulci (see the top views); the stripes, their break-up and the Y's the paper shows at
  lambda_x sqrt(lambda_y) = 0.40 need a larger box, so this page compares thresholds only.
- The start: noise of 0.1 a, not the paper's 1e-3 a, and at h = 12 a the first stage at
  0.40 stopped at its cap of 300 Newton iterations (the table says which); the fine stages
  that give every bracket all ended relaxed.
- Two resolutions: the extrapolations are lines through two points.

The runs of
2026-12-18 straddle commit 4166351 (Newton's steps gained CG's negative-curvature
direction): the h = 8 a fine runs and the h = 12 a ratios 0 and 0.5 ran before it, the rest
after; every bracket comes from relaxed stages either way.
EOF
echo "wrote $DOC"
