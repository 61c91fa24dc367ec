#include "sim/mesh/batch_slabs.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace sulci {

std::vector<std::vector<std::int32_t>> batch_slabs(const TetMesh& mesh) {
  std::vector<std::vector<std::int32_t>> slabs;
  const int ny = mesh.ny, nx = mesh.nx;
  // Slabs of two or three rows: as many as the rows allow, whatever the
  // thread count (the slabs fix the order of each row's additions).
  const int count = ny >= 4 ? 2 * (ny / 4) : 1;
  slabs.assign(std::size_t(count), {});
  std::vector<std::array<std::int32_t, 4>> keys;  // slab, k, row, i, for the order
  for (std::int32_t b = 0; b < mesh.num_batches(); ++b) {
    int kmin = mesh.nz, imin = nx, jmin = ny, jmax = -1;
    for (int t = mesh.batch_start[std::size_t(b)]; t < mesh.batch_start[std::size_t(b) + 1]; ++t)
      for (const std::int32_t n : mesh.tets[std::size_t(t)].node) {
        const int j = (n / nx) % ny;
        kmin = std::min(kmin, n / (nx * ny));
        imin = std::min(imin, n % nx);
        jmin = std::min(jmin, j);
        jmax = std::max(jmax, j);
      }
    const bool wraps = jmin == 0 && jmax == ny - 1 && ny > 2;
    if (jmax - jmin > 1 && !wraps)
      throw std::logic_error("batch_slabs: a batch spans more than two node rows");
    const int row = wraps ? ny - 1 : jmin;
    keys.push_back({std::int32_t(std::int64_t(row) * count / ny), kmin, row, imin});
  }
  std::vector<std::int32_t> order(std::size_t(mesh.num_batches()));
  for (std::size_t b = 0; b < order.size(); ++b) order[b] = std::int32_t(b);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return keys[std::size_t(a)] < keys[std::size_t(b)] ||
           (keys[std::size_t(a)] == keys[std::size_t(b)] && a < b);
  });
  for (const std::int32_t b : order) slabs[std::size_t(keys[std::size_t(b)][0])].push_back(b);
  return slabs;
}

}  // namespace sulci
