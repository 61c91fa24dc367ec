#pragma once
/// @file lattice_force_batch.h
/// The vector arithmetic of the fast force pass (sim/elastic/cube_kernel.h), kept
/// free of Eigen so that its translation unit alone may be built for wider
/// vectors (AVX-512) than the rest of the program.
///
/// Both lattices are cut into cells of eight corners, nodes (i..i+1,
/// j..j+1, k..k+1): on the rectangular lattice a cell is a cube of five
/// tetrahedra, on the hexagonal prism lattice (rows offset by half a
/// column) it holds the two triangular prisms between rows j and j+1 at
/// column i, six tetrahedra. Cells of one type share their split and
/// reference shapes; one vector lane takes one cell of a type along a row,
/// every second cell (cubes: the type is the parity of i + j + k) or every
/// third (prisms: the type is the three-colour class of corner (i, j) with
/// the parities of j and k).

#include <cstdint>

namespace sulci {

/// What the pass needs of a lattice: node counts, in-plane spacing (the box
/// is nx dx by ny dy) and the reference vertical spacing.
struct CubeLattice {
  int nx = 0, ny = 0, nz = 0;
  double dx = 1.0, dy = 1.0, a = 1.0;
};

/// The cell types' tetrahedra: corners (0..7, bit 0 = +i, bit 1 = +j,
/// bit 2 = +k), row-major (G X)^-1, grown volumes; the material.
struct CubeShapes {
  static constexpr int kMaxTypes = 12, kMaxTets = 6;
  /// 2: cubes of the rectangular lattice (two types, five tetrahedra);
  /// 3: prism pairs of the hexagonal one (twelve types, six tetrahedra).
  int stride = 2;
  int local[kMaxTypes][kMaxTets][4] = {};
  float dm_inv[kMaxTypes][kMaxTets][9] = {};
  float volume[kMaxTypes][kMaxTets] = {};
  /// Tetrahedra whose dm_inv is diagonal (their corners ordered so that the
  /// edges from corner 0 run along x, y and z): F and the forces take a
  /// third of the products.
  bool diagonal[kMaxTypes][kMaxTets] = {};
  float mu = 1.0f, K = 30.0f;
  float eta = 0.0f;  ///< elemental viscosity (the supplement's internal viscous stress)
};

/// Whether the pass adds to f or overwrites it (every node is reached, so
/// overwriting saves clearing f first).
enum class ForceMode { kAdd, kAssign };

/// Adds the elastic forces at positions x to f (or stores them), and with
/// shapes.eta > 0 the viscous forces of velocities v; returns the number of
/// inverted elements (which get no force).
std::int64_t add_cube_forces(const CubeLattice& lattice, const CubeShapes& shapes, const double* x,
                             const double* v, double* f, ForceMode mode = ForceMode::kAdd);

/// Float lanes per vector in this build (16 with AVX-512, else 8).
int cube_vector_width();

/// Bytes of the per-thread slab buffers add_cube_forces uses (more with
/// viscosity, which copies the velocities too).
double cube_buffer_bytes(const CubeLattice& lattice, int stride, bool viscous = false);

}  // namespace sulci
