#pragma once
/// @file cube_kernel.h
/// The fast elastic force pass of the rectangular and hexagonal lattices:
/// the tetrahedra of a cell (a cube's five, or the six of the two prisms
/// between two rows) are evaluated together from its eight corners, one
/// cell of one type along a row per vector lane
/// (sim/elastic/lattice_force_batch.h), in single precision. A thread copies a slab of node rows
/// into float structure-of-arrays rows (offsets from the lattice, so small numbers keep their
/// precision), so a cell's corners are two neighbouring columns of four rows; its forces gather the
/// same way and are added to the double force array. Cells of one type share their reference
/// shapes, so no per-element data is stored or streamed. Slabs run even then odd: slabs running at
/// once share no node, and each node's additions come in one order for any thread count.
///
/// Forces only: energies and diagnostics keep the double-precision
/// reference pass (sim/elastic/elastic_forces.h). With eta > 0 the viscous
/// stress of the velocities is added, as in the reference pass.

#include <array>
#include <cstdint>
#include <vector>

#include "sim/elastic/elastic_forces.h"
#include "sim/elastic/lattice_force_batch.h"
#include "sim/mesh/tet_mesh.h"

namespace sulci {

class CubeKernel {
 public:
  /// Finds the cell types of a "rect" or "hex" mesh: their splits and
  /// shapes (throws std::invalid_argument for any other layout).
  explicit CubeKernel(const TetMesh& mesh);

  /// Take the grown shapes, material and viscosity (after every change of
  /// stretch or material).
  void set_shapes(const GrownShapes& shapes, const NeoHookean& material, double eta = 0.0);

  /// Adds the elastic forces at positions x to f, and the viscous ones of
  /// velocities v when eta > 0 (v may be null without viscosity); returns
  /// the number of inverted elements (which get no force).
  std::int64_t add_forces(const double* x, double* f, const double* v = nullptr) const;

  /// As add_forces, but overwrites f (no need to clear it first).
  std::int64_t set_forces(const double* x, double* f, const double* v = nullptr) const;

  /// Bytes the kernel keeps per tetrahedron.
  double bytes_per_tet() const;

  /// How many of the cell types' tetrahedra take the diagonal path (edges
  /// from their first corner along x, y and z), summed over the types.
  int diagonal_tets() const;

 private:
  const TetMesh& mesh_;
  CubeLattice lattice_;
  CubeShapes shapes_;
  /// The mesh's shape index of each type's tetrahedra.
  std::array<std::array<int, CubeShapes::kMaxTets>, CubeShapes::kMaxTypes> shape_of_{};
  /// Their corners in the mesh's order (set_shapes may reorder them).
  int mesh_local_[CubeShapes::kMaxTypes][CubeShapes::kMaxTets][4] = {};
};

}  // namespace sulci
