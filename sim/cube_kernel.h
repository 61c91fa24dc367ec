#pragma once
/// @file cube_kernel.h
/// The fast elastic force pass of the rectangular lattice: the five
/// tetrahedra of a cube are evaluated together from its eight corners, eight
/// cubes of one parity along a row at a time in vector lanes (GCC vector
/// extensions), in single precision (edge vectors formed in double first,
/// forces added to the double force array). Cubes of one parity share the
/// five reference shapes, so no per-element data is stored or streamed.
/// Threads take slabs of rows, even slabs then odd ones: slabs running at
/// once share no node, and each node's additions come in one order for any
/// thread count.
///
/// Forces only: energies and diagnostics keep the double-precision
/// reference pass (sim/elastic_forces.h). No viscosity (eta must be 0).

#include <array>
#include <cstdint>
#include <vector>

#include "sim/elastic_forces.h"
#include "sim/tet_mesh.h"

namespace sulci {

class CubeKernel {
 public:
  /// Precomputes the corners of every cube of a "rect" mesh (throws
  /// std::invalid_argument for any other layout).
  explicit CubeKernel(const TetMesh& mesh);

  /// Take the grown shapes and material (after every change of stretch or material).
  void set_shapes(const GrownShapes& shapes, const NeoHookean& material);

  /// Adds the elastic forces at positions x to f; returns the number of
  /// inverted elements (which get no force).
  std::int64_t add_forces(const double* x, double* f) const;

  /// Bytes the kernel keeps per tetrahedron.
  double bytes_per_tet() const;

 private:
  const TetMesh& mesh_;
  int local_[2][5][4] = {};                           ///< per parity: each tet's corners
  float dm_inv_[2][5][9] = {};  ///< per parity and tet: row-major (G X)^-1
  float volume_[2][5] = {};     ///< grown reference volumes
  float mu_ = 1.0f, K_ = 30.0f;
};

}  // namespace sulci
