#pragma once
/// @file cell_side_scan.h
/// The unit-cell scan of the paper's Fig. 2: the same protocol (typically
/// the mold) run on periodic cells of several sides at fixed stretch, and
/// the side whose relaxed energy U/U_ref is lowest. The cell keeps its
/// aspect ratio (side_y / side_x of the base scenario; sqrt(3) for a
/// hexagonal mold with no side_y given) and its node counts, so the lattice
/// spacing changes with the side.

#include <functional>
#include <vector>

#include "sim/dynamics/simulation.h"
#include "sim/scenario/scenario.h"

namespace sulci {

struct SideScanPoint {
  double side_x = 0.0, side_y = 0.0;  ///< in units of h
  Diagnostics final;                  ///< the state the protocol ended in
};

struct SideScanResult {
  std::vector<SideScanPoint> points;
  /// The minimum of the parabola through the lowest point and its two
  /// neighbours (the lowest side itself at either end of the scan).
  double best_side = 0.0;
  double best_energy_ratio = 0.0;
  bool interior = false;  ///< false when the lowest energy is at an end of the scan
};

/// The aspect ratio side_y / side_x a scan of `base` keeps.
double scan_aspect(const Scenario& base);

/// Runs base's protocol (at most run.steps steps each) for every side in
/// `sides` (units of h, > 0), calling on_point after each. Throws
/// ScenarioError for an empty list or a side the scenario refuses.
SideScanResult run_side_scan(const Scenario& base, const std::vector<double>& sides,
                             const std::function<void(const SideScanPoint&)>& on_point = {});

/// Vertex of the parabola through three points (x0 < x1 < x2); returns x1
/// when they are collinear or the parabola opens downwards.
double parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2,
                       double* y_min);

}  // namespace sulci
