#pragma once
/// @file flat_stability.h
/// The linear stability of the flat, homogeneously compressed layer: where
/// the lowest eigenvalue of its energy's Hessian crosses zero is the
/// discrete layer's Biot point (the paper's supplement: the continuum's
/// lambda_x sqrt(lambda_y) = 0.544 for an incompressible half-space).
///
/// The flat state is the same in every column of the rectangular lattice,
/// whose 5-tetrahedron split repeats every 2 columns along x and y, so the
/// Hessian is reduced by Bloch waves: the exact Hessian of a 4 x 4 column
/// box of the same lattice gives every coupling, and each wave vector
/// (m_x / n_x, m_y / n_y) of the scenario's periodic box gives one dense
/// Hermitian matrix over a 2 x 2 block of columns, 12 (n_z - 1) rows. The
/// eigenvalues of all of them are those of the whole box's Hessian. A wave
/// (mx, my) labels four waves of the box: mx or mx + n_x / 2 waves along x
/// (the second zig-zags column by column on top of the first), and the
/// same along y; its lowest eigenvalue belongs to whichever is softest,
/// which for the smooth modes that turn unstable is the first.

#include <utility>
#include <vector>

#include "sim/dynamics/block_sparse_matrix.h"
#include "sim/scenario/scenario.h"

namespace sulci {

class Simulation;

/// The exact Hessian of the elastic energy alone (no contact, no mold) over
/// the free nodes at the simulation's state, as the Newton minimizer assembles it.
BlockSparseMatrix elastic_hessian(const Simulation& sim);

/// The lowest eigenvalue over the box's waves, and the wave it belongs to.
struct StabilityMode {
  double eigenvalue = 0.0;  ///< in mu a (energy per squared length)
  int mx = 0, my = 0;       ///< wave numbers along x and y: mx waves in the box's n_x columns
};

/// Where the flat layer turns unstable along a loading path.
struct StabilityThreshold {
  double stable = 1.0;    ///< lambda_x of the last stretch found stable
  double unstable = 0.0;  ///< lambda_x of the first found unstable
  StabilityMode mode;     ///< the lowest mode at `unstable`
};

class FlatLayerStability {
 public:
  /// The scenario's lattice (rectangular mesh), box and material; its load,
  /// perturbation and protocol are not used. Throws ScenarioError for an
  /// invalid scenario, the hexagonal mesh, or dense matrices (one per
  /// thread) that would not fit in the available memory.
  explicit FlatLayerStability(const Scenario& scenario);

  /// The lowest eigenvalue of the flat layer's Hessian at stretch
  /// (lambda_x, lambda_y) over all waves of the scenario's box.
  StabilityMode lowest(double lambda_x, double lambda_y) const;

  /// Whether every eigenvalue at (lambda_x, lambda_y) is positive (a
  /// Cholesky factorisation per wave: cheaper than the eigenvalues).
  bool stable(double lambda_x, double lambda_y) const;

  /// Bisection on lambda_x along lambda_y = 1 + ratio (lambda_x - 1), from
  /// the undeformed layer (stable) down to `lowest_lambda` (which must be
  /// unstable), until the bracket is narrower than `tolerance` (or than
  /// doubles resolve).
  StabilityThreshold threshold(double ratio, double tolerance, double lowest_lambda = 0.3) const;

  /// Look at these waves only (mx, my as in StabilityMode; empty: all of
  /// the box's). One short wave of a deep layer is the half-space's problem
  /// at that wavelength. Throws ScenarioError for a wave the box lacks.
  void set_waves(std::vector<std::pair<int, int>> waves);

  /// Every eigenvalue of every wave at (lambda_x, lambda_y), sorted (for tests).
  std::vector<double> spectrum(double lambda_x, double lambda_y) const;

 private:
  Scenario small_;                          ///< the 4 x 4 column box of the scenario's lattice
  int nx_, ny_;                             ///< the scenario's columns: its box's waves
  std::vector<std::pair<int, int>> waves_;  ///< set_waves(); empty: all
};

}  // namespace sulci
