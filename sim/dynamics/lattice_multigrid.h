#pragma once
/// @file lattice_multigrid.h
/// Geometric multigrid over the layer's node lattice, the preconditioner of
/// the Newton minimizer's conjugate gradients. Each level halves the node
/// counts along x, y (periodic) and z (the clamped base k = 0 stays fixed),
/// keeping every other node; the prolongation interpolates linearly in the
/// lattice indices, which reproduces translations exactly on both the
/// rectangular and the hexagonal lattice (both number nodes by (i, j, k)).
/// Coarse operators are Galerkin products P^T A P; the coarsest is solved
/// by a sparse Cholesky factorisation. One V-cycle with damped block-Jacobi
/// smoothing before and after (each level's damping from an estimate of
/// its largest eigenvalue, so that the sweeps converge) is a symmetric
/// positive definite operator, as conjugate gradients need. Deterministic on any thread count.

#include <Eigen/SparseCholesky>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/dynamics/block_sparse_matrix.h"

namespace sulci {

class LatticeMultigrid {
 public:
  /// Levels for a lattice of nx x ny x nz nodes whose free nodes (k >= 1)
  /// are the fine matrix's rows, numbered ((k - 1) ny + j) nx + i.
  LatticeMultigrid(int nx, int ny, int nz);
  ~LatticeMultigrid();

  /// Coarse operators and smoothers from the fine matrix (kept by pointer:
  /// it must outlive the calls to apply()).
  void setup(const BlockSparseMatrix& fine);
  /// z = B r, one V-cycle from a zero guess (vectors of 3 rows).
  void apply(const double* r, double* z);

  int levels() const { return int(levels_.size()); }
  /// Free nodes of level l (0: the fine lattice).
  std::int32_t nodes(int level) const;

  /// Block-Jacobi sweeps before and after the coarse correction. Each
  /// level's damping is kDamping, or kSweepBound / lambda where that is
  /// less: lambda the largest eigenvalue of D^-1 A (D the diagonal blocks),
  /// estimated by kLanczosSteps steps of Lanczos and raised by
  /// kEigenvalueMargin, so that every sweep converges (damping lambda < 2).
  static constexpr int kSweeps = 2;
  static constexpr double kDamping = 0.6;
  static constexpr double kSweepBound = 1.8;
  static constexpr int kLanczosSteps = 8;
  static constexpr double kEigenvalueMargin = 1.05;
  /// Level l's operator (0: the fine matrix; after setup()).
  const BlockSparseMatrix& matrix(int level) const { return *levels_[std::size_t(level)].matrix; }
  /// The damping level l's sweeps use (after setup()).
  double damping(int level) const { return levels_[std::size_t(level)].damping; }
  /// Coarsening stops at this many free nodes or fewer.
  static constexpr std::int32_t kCoarsestNodes = 1500;

 private:
  /// Interpolation weights of a fine node from up to eight coarse ones.
  struct Weights {
    std::array<std::int32_t, 8> node;
    std::array<double, 8> weight;
    int count = 0;
  };
  struct Level {
    int nx = 0, ny = 0, nz = 0;
    const BlockSparseMatrix* matrix = nullptr;  ///< the fine one, or `own`
    BlockSparseMatrix own;
    std::vector<double> inverse_diagonal;  ///< 9 per node
    double damping = kDamping;
    /// To the next coarser level: each node's coarse weights, and each
    /// coarse node's fine nodes with their weights (restriction P^T).
    std::vector<Weights> prolong;
    std::vector<std::int64_t> restrict_start;
    std::vector<std::pair<std::int32_t, double>> restrict_from;
    std::vector<double> x, b, r;  ///< work vectors
  };
  void cycle(std::size_t level);
  void smooth(Level& l);
  void build_galerkin(const Level& fine, Level& coarse);

  std::vector<Level> levels_;
  struct CoarseSolver;
  std::unique_ptr<CoarseSolver> coarse_;
};

}  // namespace sulci
