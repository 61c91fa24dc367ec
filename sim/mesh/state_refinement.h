#pragma once
/// @file state_refinement.h
/// Carrying a state onto a finer lattice of the same layer (sulci refine):
/// the scenario of the lattice with `factor` times the nodes along x, y and
/// z in the same box and thickness, and the positions of its nodes
/// interpolated from the coarse state's displacement field.

#include <cstdint>
#include <vector>

#include "sim/mesh/tet_mesh.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// The factors a refinement may use: 2 to 4.
inline constexpr int kMinRefineFactor = 2, kMaxRefineFactor = 4;

/// The mesh with `factor` times the nodes along each axis in the same box:
/// nx and ny times factor (periodic), (nz - 1) factor + 1 layers (base and
/// top stay), a / factor, the sides (in units of h, which is unchanged)
/// kept. Throws ScenarioError for a factor outside [2, 4].
MeshSpec refined_mesh_spec(const MeshSpec& mesh, int factor);

/// `s` on the refined mesh (every other key kept: those in units of a, as
/// contact.range, are in units of the new a), validated and checked to fit
/// in `available_bytes` (check_memory_fits). Throws ScenarioError.
Scenario refined_scenario(const Scenario& s, int factor, double available_bytes);

/// Positions of `fine`'s nodes (xyz interleaved) from positions `coarse_x`
/// of `coarse`'s: each fine node's reference position, taken into the
/// periodic box, is located in a coarse element of the reference
/// configuration (barycentric coordinates, periodic images tried), and the
/// coarse displacements u = x - X of that element's corners, combined with
/// those coordinates, are added to it. Both meshes must span the same box
/// and thickness; throws std::invalid_argument otherwise, or when a fine
/// node lies in no coarse element.
std::vector<double> refine_positions(const TetMesh& coarse, const std::vector<double>& coarse_x,
                                     const TetMesh& fine);

/// Number of elements whose edge matrix at positions x has det <= 0
/// (inverted or flat; the reference shapes all have det > 0).
std::int64_t count_inverted_elements(const TetMesh& mesh, const double* x);

}  // namespace sulci
