#include "sim/mesh/batch_slabs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

namespace sulci {
namespace {

// Every batch in one slab; an even count of slabs (or one); slabs of one
// parity share no node; each slab in layer order.
void expect_slabs_partition(const TetMesh& m) {
  const std::vector<std::vector<std::int32_t>> slabs = batch_slabs(m);
  ASSERT_TRUE(slabs.size() == 1 || slabs.size() % 2 == 0) << slabs.size() << " slabs";
  std::vector<int> seen(std::size_t(m.num_batches()), 0);
  std::vector<std::set<std::int32_t>> nodes(slabs.size());
  for (std::size_t s = 0; s < slabs.size(); ++s) {
    int last_k = -1;
    for (const std::int32_t b : slabs[s]) {
      ++seen[std::size_t(b)];
      int k = m.nz;
      for (int t = m.batch_start[std::size_t(b)]; t < m.batch_start[std::size_t(b) + 1]; ++t)
        for (const std::int32_t n : m.tets[std::size_t(t)].node) {
          nodes[s].insert(n);
          k = std::min(k, n / (m.nx * m.ny));
        }
      EXPECT_GE(k, last_k);
      last_k = k;
    }
  }
  for (const int c : seen) EXPECT_EQ(c, 1);
  for (std::size_t s = 0; s < slabs.size(); ++s)
    for (std::size_t r = s + 2; r < slabs.size(); r += 2)
      for (const std::int32_t n : nodes[s])
        ASSERT_EQ(nodes[r].count(n), 0u) << "slabs " << s << " and " << r << " share node " << n;
}

TEST(BatchSlabs, PartitionTheRectangularLattice) {
  for (const int ny : {4, 6, 8, 10, 14, 16, 26})
    expect_slabs_partition(build_rect_lattice(6, ny, 4, 1.0));
}

TEST(BatchSlabs, PartitionTheHexagonalLattice) {
  for (const int ny : {4, 6, 8, 14, 24})
    expect_slabs_partition(build_hex_prism_lattice(6, ny, 4, 1.0));
}

TEST(BatchSlabs, EvenSlabsOnALargeLattice) {
  const TetMesh m = build_rect_lattice(8, 96, 3, 1.0);
  EXPECT_EQ(batch_slabs(m).size(), 48u);
}

}  // namespace
}  // namespace sulci
