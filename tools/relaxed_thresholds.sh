#!/usr/bin/env bash
# Prints the thresholds of one relaxed unloading, read from its protocol.csv:
#   "star_lo star_hi unfold_lo unfold_hi relaxed stages"
# lambda* is bracketed by the first pair of consecutive folded stages whose
# U/U_ref goes from below 1 to 1 or above, the unfolding by the first folded
# stage followed by a flat one (no sulcus and no contact); both stages of a
# pair must have ended relaxed, and "-" stands where no pair qualifies.
# Used by tools/relaxed_summary.sh and by the relaxed-threshold ctest.
#   tools/relaxed_thresholds.sh RUN/protocol.csv
set -euo pipefail
f=$1
column() { head -1 "$f" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
awk -F, -v l="$(column lambda_x)" -v u="$(column energy_ratio)" -v c="$(column contacts)" \
  -v i="$(column sulci_I)" -v y="$(column sulci_Y)" -v n="$(column networks)" \
  -v r="$(column relaxed)" '
  NR == 1 { next }
  {
    folded = $c > 0 || $i + $y + $n > 0
    stages++; if ($r == 1) relaxed++
    if (have && prev_relaxed && $r == 1) {
      if (prev_folded && folded && prev_u < 1 && $u >= 1 && slo == "") { slo = prev_l; shi = $l }
      if (prev_folded && !folded && ulo == "") { ulo = prev_l; uhi = $l }
    }
    have = 1; prev_relaxed = ($r == 1); prev_folded = folded; prev_u = $u; prev_l = $l
  }
  END {
    printf "%s %s %s %s %d %d\n", slo == "" ? "-" : slo, shi == "" ? "-" : shi,
      ulo == "" ? "-" : ulo, uhi == "" ? "-" : uhi, relaxed, stages
  }' "$f"
