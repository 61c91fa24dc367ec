#pragma once
/// @file surface_intersections.h
/// Counting where the free surface passes through itself: a check on the
/// contact model and a diagnostic of broken runs.

#include <cstdint>

#include "sim/mesh/tet_mesh.h"

namespace sulci {

/// Number of pairs of surface triangles that share no node and intersect, at
/// positions x (xyz interleaved, whole mesh), with periodic images.
std::int64_t count_surface_intersections(const TetMesh& mesh, const double* x);

}  // namespace sulci
