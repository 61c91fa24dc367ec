#pragma once
// Checks every mesh layout must pass, shared by the rect and hex mesh tests.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

#include "sim/dynamics/simulation.h"
#include "sim/mesh/tet_mesh.h"

namespace sulci::testing {

/// Every face is shared by two tetrahedra except those of the base and top.
inline void expect_faces_shared_except_top_and_bottom(const TetMesh& m) {
  std::map<std::array<int, 3>, int> faces;
  for (const Tet& t : m.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f{};
      int k = 0;
      for (int v = 0; v < 4; ++v)
        if (v != skip) f[std::size_t(k++)] = t.node[std::size_t(v)];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  const int layer = m.nx * m.ny;
  int boundary = 0;
  for (const auto& [f, count] : faces) {
    ASSERT_LE(count, 2);
    if (count == 1) {
      ++boundary;
      const int k0 = f[0] / layer, k1 = f[1] / layer, k2 = f[2] / layer;
      EXPECT_TRUE(k0 == k1 && k1 == k2 && (k0 == 0 || k0 == m.nz - 1));
    }
  }
  EXPECT_EQ(boundary, 2 * int(m.surface.size()));
}

/// The top surface's triangles lie on the top layer, run counter-clockwise
/// seen from above and tile the periodic box exactly once.
inline void expect_surface_tiles_top_counter_clockwise(const TetMesh& m) {
  double area = 0.0;
  for (const SurfaceTriangle& tri : m.surface) {
    Eigen::Vector3d p[3];
    for (int v = 0; v < 3; ++v) {
      ASSERT_GE(tri.node[std::size_t(v)], m.first_surface_node());
      p[v] = Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * std::size_t(tri.node[std::size_t(v)])]) +
             image_offset(m, tri.image, v);
    }
    const double z = (p[1] - p[0]).cross(p[2] - p[0]).z();
    EXPECT_GT(z, 0.0);
    area += 0.5 * z;
  }
  EXPECT_NEAR(area, m.box_x * m.box_y, 1e-9 * m.box_x * m.box_y);
}

/// The simulation's forces at `nodes` equal minus the central difference of
/// its energy (step 1e-6) to 1e-6.
inline void expect_forces_are_minus_energy_gradient(Simulation& sim,
                                                    const std::vector<int>& nodes) {
  const DynamicState base = sim.state();
  const std::vector<double> f = sim.evaluate_forces();
  for (int node : nodes)
    for (int d = 0; d < 3; ++d) {
      const double h = 1e-6;
      DynamicState p = base, q = base;
      p.x[3 * std::size_t(node) + std::size_t(d)] += h;
      q.x[3 * std::size_t(node) + std::size_t(d)] -= h;
      sim.restore(p);
      const double ep = sim.diagnostics().energy;
      sim.restore(q);
      const double eq = sim.diagnostics().energy;
      EXPECT_NEAR(f[3 * std::size_t(node) + std::size_t(d)], -(ep - eq) / (2 * h), 1e-6)
          << "node " << node << " dim " << d;
    }
  sim.restore(base);
}

}  // namespace sulci::testing
