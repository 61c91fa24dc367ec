#pragma once
/// @file newton_minimizer.h
/// Newton's method on the layer's total energy (elastic, self-contact and
/// mold) at fixed stretch: dynamics.integrator = "newton". Each iteration
/// assembles the exact Hessian and, where CG needs it, one made of blocks
/// projected to positive semi-definite (each tetrahedron's block through
/// its material tangent's closed-form eigensystem, each contact pair's
/// 12 x 12 block numerically; the mold's Gauss-Newton 3 x 3 ones serve
/// both). The Newton direction comes from conjugate gradients preconditioned by
/// lattice multigrid (sim/dynamics/lattice_multigrid.h) built on a PSD
/// surrogate of the Hessian (shear and bulk stiffness at the current state
/// and the contacts' Gauss-Newton blocks: about 4 times cheaper to
/// assemble than projected blocks, which need an SVD per element). CG runs on the exact Hessian
/// first: near a minimum it is positive definite and gives quadratic convergence, which projected
/// blocks cannot (a compressed element's rotations are indefinite, and
/// projecting them stiffens the soft modes of the whole layer). Where CG
/// meets negative curvature it stops with the descent direction it has
/// plus the negative-curvature direction it met, oriented downhill
/// (truncated Newton), or, at its first step, solves with the projected
/// matrix instead. The iteration then backtracks along the direction on
/// the energy, accepting no step that inverts an element or adds a surface
/// self-intersection. The iteration keeps no
/// state of its own: each one starts from the positions alone, so a
/// checkpoint between iterations resumes bit-identically.

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/contact/contact_model.h"
#include "sim/contact/mold_stamp.h"
#include "sim/dynamics/block_sparse_matrix.h"
#include "sim/dynamics/lattice_multigrid.h"
#include "sim/elastic/elastic_forces.h"
#include "sim/mesh/tet_mesh.h"

namespace sulci {

/// What the energy is made of: the mesh with its grown shapes and
/// material, and the contact model and mold where they are on (null otherwise).
struct EnergyTerms {
  const TetMesh* mesh = nullptr;
  const GrownShapes* shapes = nullptr;
  NeoHookean material;
  ContactModel* contact = nullptr;
  const MoldStamp* mold = nullptr;
};

/// One iteration's account.
struct NewtonReport {
  double energy_before = 0.0, energy = 0.0;
  double residual_before = 0.0;  ///< largest nodal force as the iteration began
  double residual = 0.0;         ///< ... and at its end (double precision)
  int cg_iterations = 0;
  int line_search_trials = 0;
  double step = 0.0;  ///< accepted step length along the Newton direction (0: none)
  int shifts = 0;     ///< diagonal shifts the line search needed
  /// Wall seconds spent assembling (Hessians and the preconditioner), in
  /// the linear solves and in the line search's energy evaluations.
  double assemble_seconds = 0.0, solve_seconds = 0.0, search_seconds = 0.0;
  bool truncated = false;  ///< CG met negative curvature
  bool projected = false;  ///< the direction came from the projected Hessian
};

class NewtonMinimizer {
 public:
  explicit NewtonMinimizer(const TetMesh& mesh);
  ~NewtonMinimizer();

  /// One Newton iteration from positions x (whole mesh, xyz interleaved; the
  /// base nodes are left where they are). x is changed only to an accepted step.
  NewtonReport iterate(const EnergyTerms& terms, std::vector<double>& x);

  /// Energy, forces and the largest nodal force at x, in double precision.
  struct Evaluation {
    double energy = 0.0;
    std::int64_t inverted = 0;
    double residual = 0.0;
    std::vector<double> force;  ///< whole mesh
  };
  void evaluate(const EnergyTerms& terms, const double* x, Evaluation& out);

  /// The exact Hessian over the free nodes at x, where the last evaluate()
  /// was made (the contact pairs in range come from it), and the
  /// preconditioner, built on a PSD surrogate that needs no
  /// eigen-decomposition (element_hessian.h; the contact pairs'
  /// Gauss-Newton blocks).
  /// Contact pairs past the range by less than `entering_margin` (at most
  /// the contact model's near skin) join the Hessian and the preconditioner
  /// with the Gauss-Newton block they would carry in range.
  void assemble(const EnergyTerms& terms, const double* x, double entering_margin = 0.0);
  /// The projected Hessian at the same x (made at most once per assemble()).
  void assemble_projected(const EnergyTerms& terms, const double* x);
  const BlockSparseMatrix& hessian() const { return exact_; }
  const BlockSparseMatrix& projected_hessian() const { return projected_; }

  /// How a solve ended.
  struct Solve {
    int iterations = 0;
    bool negative_curvature = false;  ///< stopped at a direction p with p^T H p <= 0
  };
  /// Solve H s = rhs (free-node vectors; H the exact Hessian, or the
  /// projected one) by preconditioned conjugate gradients to
  /// |H s - rhs| <= rel_tol |rhs|.
  Solve solve(bool projected, const double* rhs, double* s, double rel_tol, int max_iterations);

  /// Multigrid levels of the preconditioner.
  int levels() const { return multigrid_->levels(); }

  /// At most this many CG iterations per solve, and line-search halvings.
  static constexpr int kMaxCgIterations = 2000;
  static constexpr int kMaxHalvings = 30;
  /// The most a node may move in one iteration, in lattice spacings a.
  static constexpr double kMaxMove = 1.0;
  /// Where CG meets negative curvature, the direction it met is added to
  /// the truncated step, this many times the step's length (0: the
  /// truncated step alone, as before; for comparisons).
  static constexpr double kNegativeCurvatureScale = 3.0;
  void set_negative_curvature_scale(double scale) { negative_curvature_scale_ = scale; }

 private:
  void build_pattern(const std::vector<ContactModel::PairInRange>& pairs);
  /// Adds the negative-curvature direction of the last solve to `step`.
  void add_negative_curvature(const double* f, double* step, std::int64_t n) const;

  const TetMesh& mesh_;
  std::vector<std::vector<std::int32_t>> element_columns_;  ///< per free node
  /// The batches by slab of rows along y, each slab in lattice order.
  std::vector<std::vector<std::int32_t>> slabs_;
  void fill(const EnergyTerms& terms, const double* x, bool projected);
  BlockSparseMatrix exact_, surrogate_, projected_;
  bool projected_ready_ = false;
  std::unique_ptr<LatticeMultigrid> multigrid_;
  std::vector<ContactModel::PairInRange> pairs_;
  std::vector<ContactModel::PairInRange> entering_;  ///< pairs just past the range
  std::vector<double> batch_energy_, mold_blocks_;
  std::vector<double> r_, z_, p_, q_;  ///< CG work vectors
  double negative_curvature_scale_ = kNegativeCurvatureScale;
};

}  // namespace sulci
