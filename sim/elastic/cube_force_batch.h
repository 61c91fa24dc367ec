#pragma once
/// @file cube_force_batch.h
/// The vector arithmetic of the fast force pass (sim/elastic/cube_kernel.h), kept
/// free of Eigen so that its translation unit alone may be built for wider
/// vectors (AVX-512) than the rest of the program.

#include <cstdint>

namespace sulci {

/// What the pass needs of a "rect" lattice: node counts, in-plane spacing
/// (the box is nx dx by ny dy) and the reference vertical spacing.
struct CubeLattice {
  int nx = 0, ny = 0, nz = 0;
  double dx = 1.0, dy = 1.0, a = 1.0;
};

/// The two parities' five tetrahedra: corners (0..7, bit 0 = +x, bit 1 = +y,
/// bit 2 = +z), row-major (G X)^-1, grown volumes; the material.
struct CubeShapes {
  int local[2][5][4] = {};
  float dm_inv[2][5][9] = {};
  float volume[2][5] = {};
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
double cube_buffer_bytes(const CubeLattice& lattice, bool viscous = false);

}  // namespace sulci
