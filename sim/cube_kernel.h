#pragma once
/// @file cube_kernel.h
/// The fast elastic force pass of the rectangular lattice (issue 7): the
/// five tetrahedra of a cube are evaluated together from its eight corners,
/// eight cubes of one colour at a time in structure-of-arrays lanes that the
/// compiler vectorises, in single precision (edge vectors are formed in
/// double first, forces added to the double force array). Every cube of a
/// colour has the same parity, so the five reference shapes are constants of
/// the batch; cubes of one colour share no node, so their forces are added
/// without races, and in the same order for any thread count.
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
  struct ShapeConstants {
    float dm_inv[9];  ///< row-major (G X)^-1
    float volume;
  };
  const TetMesh& mesh_;
  std::vector<std::array<std::int32_t, 8>> corners_;  ///< per cube (batch), corner c = dx + 2 dy + 4 dz
  std::vector<std::uint8_t> wraps_;                   ///< per cube: bit 0 wraps in x, bit 1 in y (corners with dx/dy = 1)
  int local_[2][5][4] = {};                           ///< per parity: each tet's corners
  ShapeConstants shape_[2][5] = {};
  std::vector<std::uint8_t> color_parity_;
  float mu_ = 1.0f, K_ = 30.0f;
};

}  // namespace sulci
