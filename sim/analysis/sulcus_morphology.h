#pragma once
/// @file sulcus_morphology.h
/// The shapes of a sulcus pattern measured on its skeleton
/// (sulcus_analysis.h): each junction classified by the angles between its
/// arms, the directions of the sulci against the lattice axes, and the
/// arrangement of the Y centres (nearest-neighbour distances and the
/// six-fold bond order psi_6).
///
/// Arms: from a junction cluster each branch is followed up to kArmLength
/// nodes (or to its end or the next junction); the arm's direction runs from
/// the cluster's centre to where that walk stopped. A junction of three arms
/// whose three angles all lie within 120 +- 25 degrees is a Y, one whose
/// widest angle is at least 150 degrees a T, one of four arms a crossing;
/// anything else is counted as other. Directions: at every branch node with
/// two skeleton neighbours, the chord between the nodes kChord steps away
/// along the branch on either side, folded into [0, 180) degrees from x.

#include <array>
#include <utility>
#include <vector>

#include "sim/analysis/sulcus_analysis.h"

namespace sulci {

enum class JunctionKind { kY, kT, kCrossing, kOther };

/// One junction: its centre (in the raster's cells, periodic), its arms'
/// angles between neighbours (degrees, counter-clockwise order, summing
/// to 360) and its kind.
struct JunctionShape {
  double x = 0.0, y = 0.0;
  std::vector<double> gaps;
  JunctionKind kind = JunctionKind::kOther;
};

struct SulcusMorphology {
  std::vector<JunctionShape> junctions;
  int Y = 0, T = 0, crossings = 0, other = 0;
  /// Branch directions in 15-degree bins from the x axis, [0, 15) first.
  std::array<int, 12> directions{};
  /// Of those directions, the share within 15 degrees of the x or y axis
  /// (a third when the directions are spread evenly).
  double axis_share = 0.0;
  /// Y centres: mean and standard deviation of the nearest-neighbour
  /// distance (in the units of sx and sy), and the mean of the local
  /// six-fold bond order |psi_6| over their six nearest neighbours (1 on a
  /// triangular lattice; NaN with fewer than seven Y's, 0 with fewer than two).
  double nearest_mean = 0.0, nearest_std = 0.0, psi6 = 0.0;
};

/// Arms are followed this many nodes; directions use chords this many steps each way.
inline constexpr int kArmLength = 5;
inline constexpr int kChord = 3;

/// Nearest-neighbour distances and the mean local six-fold bond order of
/// points in a periodic box (the nearest image of each other point counts;
/// psi_6 is NaN with fewer than seven points, everything 0 with fewer than two).
struct CentreArrangement {
  double nearest_mean = 0.0, nearest_std = 0.0, psi6 = 0.0;
};
CentreArrangement centre_arrangement(const std::vector<std::pair<double, double>>& centres,
                                     double box_x, double box_y);

/// Measure a skeleton of an nx x ny periodic raster whose cells are sx by sy.
SulcusMorphology measure_morphology(const SulcusAnalysis& a, int nx, int ny, double sx = 1.0,
                                    double sy = 1.0);

}  // namespace sulci
