#pragma once
/// @file batch_slabs.h
/// The mesh's batches grouped into slabs of whole rows along y, for passes
/// that add into per-node rows (matrix assembly, matrix-free products):
/// the even slabs share no node with each other, nor the odd ones, so
/// taking the even ones in parallel and then the odd ones gives every node
/// its terms in one order on any thread count, while each slab writes its
/// own rows in lattice order.

#include <cstdint>
#include <vector>

#include "sim/mesh/tet_mesh.h"

namespace sulci {

/// Slab s lists its batches ordered by layer k, row and column: 2 (ny / 4)
/// slabs of two or three rows each (one slab when ny < 4), fixed by the
/// mesh alone. Each
/// batch's tetrahedra must span node rows j and j + 1 (mod ny), as the
/// cubes and prisms of both lattices do.
std::vector<std::vector<std::int32_t>> batch_slabs(const TetMesh& mesh);

}  // namespace sulci
