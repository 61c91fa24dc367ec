#pragma once
/// @file elastic_forces.h
/// Nodal forces and energy of the neo-Hookean layer with lateral growth,
/// F = A (G Â)^-1, plus the internal viscous stress sigma_eta = eta D.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/core/neo_hookean.h"
#include "sim/mesh/tet_mesh.h"

namespace sulci {

/// The reference shapes after growth G = diag(gx, gy, gz): (G Â)^-1 and the
/// grown reference volume det(G Â)/6 of each shape. Recomputed whenever G
/// changes, which is how lambda changes live without remeshing.
struct GrownShapes {
  std::vector<Eigen::Matrix3d> dm_inv;
  std::vector<double> volume;
};

/// Grow every reference shape of the mesh by G = diag(gx, gy, gz).
GrownShapes grow_shapes(const TetMesh& mesh, const Eigen::Vector3d& growth);

/// Edge matrix Ds = [x1-x0, x2-x0, x3-x0] of a tetrahedron at positions x
/// (xyz interleaved), with periodic images applied.
Eigen::Matrix3d edge_matrix(const TetMesh& mesh, const Tet& tet, const double* x);

/// What an energy evaluation reports besides forces.
struct ElasticTally {
  double energy = 0.0;        ///< elastic energy, summed in a fixed order
  std::int64_t inverted = 0;  ///< elements with J <= 0 (their energy is not added)
};

/// Parameters of one force evaluation.
struct ElasticParams {
  NeoHookean material;
  double eta = 0.0;  ///< elemental viscosity
};

/// Adds elastic (and, with eta > 0 and v given, viscous) forces into f and
/// returns the number of inverted elements (J <= 0), which add no force.
/// Threads add into f colour by colour, so every node receives its
/// contributions in the same order whatever the thread count. With tally
/// non-null, per-batch energies are written to batch_energy (resized to the
/// number of batches) and summed in batch order.
std::int64_t add_elastic_forces(const TetMesh& mesh, const GrownShapes& shapes,
                                const ElasticParams& params, const double* x, const double* v,
                                double* f, ElasticTally* tally, std::vector<double>* batch_energy);

/// Energy (when want_energy; else 0), forces on the four vertices (columns)
/// and J of one tetrahedron: the element kernel of add_elastic_forces.
struct TetResult {
  double energy = 0.0;
  double J = 0.0;
  Eigen::Matrix<double, 3, 4> force;
};
TetResult tet_elastic(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv, double volume,
                      const NeoHookean& material, bool want_energy = true);

/// Viscous forces on the four vertices from sigma_eta = eta sym(L Ds^-1),
/// L = [v1-v0, v2-v0, v3-v0]; they are -vol * sigma_eta * Ds^-T, the face
/// tractions of the supplement shared equally by each face's vertices.
Eigen::Matrix<double, 3, 4> tet_viscous(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dv,
                                        double eta);

}  // namespace sulci
