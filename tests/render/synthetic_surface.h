#pragma once
// Surfaces with known geometry and fields, for renderer tests.
#include <cmath>
#include <functional>

#include "common/surface_snapshot.h"

namespace sulci::testing {

/// An n x n periodic cell of side `box` with height z(x, y) and every field
/// set to value(x, y).
inline SurfaceSnapshot synthetic_surface(int n, float box,
                                         const std::function<float(float, float)>& z,
                                         const std::function<float(float, float)>& value) {
  SurfaceSnapshot s;
  s.nx = s.ny = n;
  s.box_x = s.box_y = box;
  const float a = box / float(n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = float(i) * a, y = float(j) * a;
      s.position.insert(s.position.end(), {x, y, z(x, y)});
      for (auto& f : s.field) f.push_back(value(x, y));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto g = [&](int di, int dj) { return std::uint32_t(s.grid_index(i + di, j + dj)); };
      s.triangles.insert(s.triangles.end(), {g(0, 0), g(1, 0), g(1, 1), g(0, 0), g(1, 1), g(0, 1)});
    }
  double mean = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) mean += s.position[3 * std::size_t(s.grid_index(i, j)) + 2];
  s.mean_height = float(mean / (n * n));
  return s;
}

}  // namespace sulci::testing
