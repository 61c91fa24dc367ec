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
  double widest = 0.0;
  bool finite = true;
  for (std::size_t t = 0; t < nt; ++t) {
    for (int v = 0; v < 3; ++v)
      tri[t][v] = Eigen::Map<const Eigen::Vector3d>(x + 3 * std::size_t(m.surface[t].node[v])) +
                  image_offset(m, m.surface[t].image, v);
    lo[t] = tri[t][0].cwiseMin(tri[t][1]).cwiseMin(tri[t][2]);
    hi[t] = tri[t][0].cwiseMax(tri[t][1]).cwiseMax(tri[t][2]);
    widest = std::max({widest, hi[t].x() - lo[t].x(), hi[t].y() - lo[t].y()});
    finite = finite && lo[t].allFinite() && hi[t].allFinite();
  }
  // Triangles binned in columns of the plane by the corner of their box: with
  // columns at least as wide as any box, two boxes that overlap have corners
  // in the same or neighbouring columns.
  const int gx = finite ? std::max(1, int(std::min(1e4, m.box_x / std::max(widest, 1e-9)))) : 1;
  const int gy = finite ? std::max(1, int(std::min(1e4, m.box_y / std::max(widest, 1e-9)))) : 1;
  auto column_of = [&](double v, double box, int g) {
    const double u = v - box * std::floor(v / box);
    return std::clamp(int(u / box * g), 0, g - 1);
  };
  std::vector<std::int32_t> start(std::size_t(gx) * gy + 1, 0), cell(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    cell[t] =
        finite ? column_of(lo[t].y(), m.box_y, gy) * gx + column_of(lo[t].x(), m.box_x, gx) : 0;
    ++start[std::size_t(cell[t]) + 1];
  }
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::int32_t> members(nt), fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    members[std::size_t(fill[std::size_t(cell[t])]++)] = std::int32_t(t);
  std::int64_t count = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : count)
  for (std::size_t a = 0; a < nt; ++a) {
    const int cx = cell[a] % gx, cy = cell[a] / gx;
    // The distinct neighbouring columns (fewer than nine on a narrow grid).
    int seen[9], nseen = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int c = ((cy + dy + gy) % gy) * gx + (cx + dx + gx) % gx;
        if (std::find(seen, seen + nseen, c) == seen + nseen) seen[nseen++] = c;
      }
    for (int s = 0; s < nseen; ++s)
      for (std::int32_t k = start[std::size_t(seen[s])]; k < start[std::size_t(seen[s]) + 1]; ++k) {
        const std::size_t b = std::size_t(members[std::size_t(k)]);
        if (b <= a) continue;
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
  }
  return count;
}

}  // namespace sulci
