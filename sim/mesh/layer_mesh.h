#pragma once
/// @file layer_mesh.h
/// The mesh a scenario asks for: its kind, node counts and box.

#include "sim/mesh/tet_mesh.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// Builds mesh.kind ("rect" or "hex") with the box given by mesh.side_x and
/// mesh.side_y (in units of h; 0 keeps the lattice's natural side). Throws
/// std::invalid_argument for counts the kind cannot close periodically.
TetMesh build_layer_mesh(const MeshSpec& spec);

/// The periodic box (x, y) the spec gives, without building the mesh.
void layer_box(const MeshSpec& spec, double* box_x, double* box_y);

/// Tetrahedra per node column cell: 5 for "rect", 6 for "hex".
int tets_per_cell(const MeshSpec& spec);

}  // namespace sulci
