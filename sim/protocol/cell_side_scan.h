#pragma once
/// @file cell_side_scan.h
/// The unit-cell scan of the paper's Fig. 2: the same protocol (typically
/// the mold) run on periodic cells of several sides at fixed stretch, and
/// the side whose relaxed energy U/U_ref is lowest. The cell keeps its
/// aspect ratio (side_y / side_x of the base scenario; sqrt(3) for a
/// hexagonal mold with no side_y given). By default it keeps its node counts,
/// so the lattice spacing changes with the side (as the paper's scan); with
/// ScanSpacing::kFixed it keeps the base's in-plane spacing instead, so the
/// node counts grow with the side and every cell has the same resolution.

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "sim/dynamics/simulation.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// What a scan holds fixed as the side changes.
enum class ScanSpacing { kNodeCounts, kFixed };

struct SideScanPoint {
  double side_x = 0.0, side_y = 0.0;  ///< in units of h
  std::int64_t nx = 0, ny = 0;        ///< the cell's node counts
  Diagnostics final;                  ///< the state the protocol ended in
};

struct SideScanResult {
  std::vector<SideScanPoint> points;
  /// The minimum of the parabola through the lowest point and its two
  /// neighbours (the lowest side itself at either end of the scan).
  double best_side = 0.0;
  double best_energy_ratio = 0.0;
  bool interior = false;  ///< false when the lowest energy is at an end of the scan
  bool fitted = false;    ///< best_side is a trusted parabola vertex, not the lowest side
};

/// The aspect ratio side_y / side_x a scan of `base` keeps.
double scan_aspect(const Scenario& base);

/// The node counts (nx, ny) of a side_x by side_y cell (units of h) whose
/// in-plane spacing is base's, each rounded to the nearest count its mesh
/// kind closes periodically (even; nx a multiple of 3 on the hex mesh).
std::pair<std::int64_t, std::int64_t> counts_at_spacing(const Scenario& base, double side_x,
                                                        double side_y);

/// The scenario of every side in `sides` (units of h), sorted by side, each
/// validated and checked to fit in memory before any is run. Throws
/// ScenarioError naming the side for an empty list, a side named twice, or a
/// side whose cell the scenario refuses.
std::vector<Scenario> side_scenarios(const Scenario& base, const std::vector<double>& sides,
                                     ScanSpacing spacing = ScanSpacing::kNodeCounts);

/// Runs base's protocol (at most run.steps steps each) for every side in
/// `sides` (units of h, > 0), calling on_point after each. Every side is
/// checked first (side_scenarios), so a bad one stops the scan before any
/// work.
SideScanResult run_side_scan(const Scenario& base, const std::vector<double>& sides,
                             const std::function<void(const SideScanPoint&)>& on_point = {},
                             ScanSpacing spacing = ScanSpacing::kNodeCounts);

/// Vertex of the parabola through three points (x0 < x1 < x2); returns x1
/// (and y1) when they are collinear, the parabola opens downwards, or its
/// vertex would lie below y1 by more than the smaller rise from y1 to y0 or
/// y2: three samples that far from a parabola do not locate a minimum.
double parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2,
                       double* y_min);

}  // namespace sulci
