#pragma once
/// @file sulcus_analysis.h
/// Sulci found on the surface and classified: I (a line with no junction),
/// Y (triple junctions on a tree: two Y's sharing an arm count as two), or
/// a network (junctions joined into cycles, as on a honeycomb).
///
/// The input is a mask on a periodic nx x ny raster of the box (1 where a
/// sulcus runs: a surface node in self-contact, or sunk well below the mean
/// surface, lies there now). It is closed by one
/// dilation, thinned to a one-node skeleton (Zhang-Suen, periodic), and
/// stripped of spurs shorter than kSpur nodes. Junctions are clusters of
/// skeleton nodes where three or more separate branches meet (crossing number); branches are what
/// is left between them. A component with no junction is an I (a stripe
/// closing across the box counts as one), a tree with J junctions is J Y's,
/// and a component with a cycle (E - V + 1 > 0 in the junction graph) is a
/// network.

#include <cstdint>
#include <vector>

#include "sim/dynamics/diagnostics.h"

namespace sulci {

class Simulation;

struct SulcusAnalysis {
  SulcusCounts counts;
  std::vector<std::uint8_t> skeleton;  ///< the thinned, pruned mask
  std::vector<std::uint8_t> junction;  ///< 1 on junction nodes
};

/// Surface nodes this many lattice spacings below the mean surface count as
/// in a sulcus even where its walls do not touch yet.
inline constexpr double kSulcusDepth = 0.5;

/// Spurs up to this many nodes long are pruned before classification.
inline constexpr int kSpur = 2;

/// Analyse a periodic nx x ny mask (index j * nx + i).
SulcusAnalysis analyse_sulci(const std::vector<std::uint8_t>& mask, int nx, int ny);

/// The mask of a simulation's surface on an nx x ny raster of its box: the
/// cells under surface nodes in self-contact at the last force evaluation
/// or sunk more than kSulcusDepth a below the mean surface
/// (placed where they are now, so the surface folded into a sulcus falls
/// onto its line).
std::vector<std::uint8_t> sulcus_mask(const Simulation& sim);

/// analyse_sulci(sulcus_mask(sim)) after a force evaluation that refreshes the contact flags.
SulcusCounts count_sulci(Simulation& sim);

/// The state's diagnostics with its sulci counted (when contact is on: the
/// counts rest on the contact flags).
Diagnostics measure_state(Simulation& sim);

}  // namespace sulci
