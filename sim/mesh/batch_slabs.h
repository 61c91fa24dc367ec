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

/// body(tet) for every tetrahedron of `slabs` (as batch_slabs gives them):
/// the even slabs in parallel, then the odd ones, each slab's tetrahedra in
/// order on one thread. body may add into the rows of its tetrahedron's
/// nodes without atomics, and each row receives its terms in the same
/// order on any thread count.
template <class Body>
void for_each_tet_by_slab(const TetMesh& mesh, const std::vector<std::vector<std::int32_t>>& slabs,
                          Body&& body) {
  const int count = int(slabs.size());
  for (int parity = 0; parity < 2; ++parity) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int sl = parity; sl < count; sl += 2)
      for (const std::int32_t b : slabs[std::size_t(sl)])
        for (int t = mesh.batch_start[std::size_t(b)]; t < mesh.batch_start[std::size_t(b) + 1];
             ++t)
          body(mesh.tets[std::size_t(t)]);
  }
}

}  // namespace sulci
