#pragma once
/// @file elastic_hessian_product.h
/// The elastic energy's Hessian applied to a vector without forming the
/// matrix: per tetrahedron the directional derivative of the first Piola
/// stress, dP = A : dF with dF = dDs Dm^-1, spread to its vertices as the
/// forces are. It needs no storage beyond the positions, so Newton's
/// products on lattices whose matrices do not fit in memory can use it.

#include <cstdint>
#include <vector>

#include "sim/elastic/elastic_forces.h"

namespace sulci {

/// The product for one mesh, its batches grouped once (batch_slabs.h).
class ElasticHessianProduct {
 public:
  explicit ElasticHessianProduct(const TetMesh& mesh);

  /// out += H v over the whole mesh (xyz interleaved; H the exact elastic
  /// Hessian at positions x, as NewtonMinimizer::hessian() holds it for
  /// the free nodes). Inverted elements (J <= 0) contribute nothing, as in
  /// tet_hessian(). Each node receives its terms in the same order on any
  /// thread count.
  void add(const GrownShapes& shapes, const NeoHookean& material, const double* x, const double* v,
           double* out) const;

 private:
  const TetMesh& mesh_;
  std::vector<std::vector<std::int32_t>> slabs_;
};

}  // namespace sulci
