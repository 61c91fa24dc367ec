#include "sim/contact/surface_intersections.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/contact/surface_geometry.h"
#include "sim/core/periodic.h"

namespace sulci {

std::int64_t count_surface_intersections(const TetMesh& m, const double* x) {
  const std::size_t nt = m.surface.size();
  std::vector<std::array<Eigen::Vector3d, 3>> tri(nt);
  std::vector<Eigen::Vector3d> lo(nt), hi(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int v = 0; v < 3; ++v)
      tri[t][v] = Eigen::Map<const Eigen::Vector3d>(x + 3 * std::size_t(m.surface[t].node[v])) +
                  image_offset(m, m.surface[t].image, v);
    lo[t] = tri[t][0].cwiseMin(tri[t][1]).cwiseMin(tri[t][2]);
    hi[t] = tri[t][0].cwiseMax(tri[t][1]).cwiseMax(tri[t][2]);
  }
  std::int64_t count = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : count)
  for (std::size_t a = 0; a < nt; ++a)
    for (std::size_t b = a + 1; b < nt; ++b) {
      // Move b to its periodic image nearest to a (by box centres), then reject by boxes.
      const Eigen::Vector3d gap = 0.5 * (lo[b] + hi[b] - lo[a] - hi[a]);
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();
      shift.x() = -m.box_x * nearest_periods(gap.x(), m.box_x);
      shift.y() = -m.box_y * nearest_periods(gap.y(), m.box_y);
      if (((lo[b] + shift).array() > hi[a].array()).any() ||
          ((hi[b] + shift).array() < lo[a].array()).any())
        continue;
      const auto& ta = m.surface[a].node;
      const auto& tb = m.surface[b].node;
      bool shared = false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) shared = shared || ta[i] == tb[j];
      if (shared) continue;
      const Eigen::Vector3d u[3] = {tri[b][0] + shift, tri[b][1] + shift, tri[b][2] + shift};
      if (triangles_intersect(tri[a].data(), u)) ++count;
    }
  return count;
}

}  // namespace sulci
