#include "sim/analysis/surface_snapshot_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/homogeneous_state.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

// The cut sides: four boundary faces of nz x (n + 1) vertices and the base,
// unwrapped so the faces at x = box_x and y = box_y are the ones at 0
// shifted by the box, and their top rims are the surface grid's edges.
TEST(SideFaces, AreTheLatticeBoundaryUnwrappedAndMeetTheSurfaceAtItsEdges) {
  for (const MeshKind kind : {MeshKind::kRect, MeshKind::kHex}) {
    Scenario sc = testing::small_layer(12, 8, 4, 0.7, 0.2);
    sc.mesh.kind = kind;
    Simulation sim(sc);
    const SurfaceSnapshot s = make_surface_snapshot(sim);
    const SideFaces& f = s.sides;
    const int nx = s.nx, ny = s.ny, nz = sim.mesh().nz;
    const std::size_t face_y = std::size_t(ny + 1) * nz, face_x = std::size_t(nx + 1) * nz;
    ASSERT_EQ(f.vertex_count(), 2 * (face_y + face_x) + std::size_t(nx + 1) * (ny + 1))
        << mode_name(kind);
    EXPECT_EQ(f.triangles.size(),
              3 * 2 * std::size_t(2 * (ny * (nz - 1) + nx * (nz - 1)) + nx * ny));
    for (std::uint32_t v : f.triangles) ASSERT_LT(v, f.vertex_count());
    EXPECT_TRUE(f.field[int(SurfaceField::kContact)].empty()) << "contact is a surface property";
    for (int field : {0, 1, 2}) EXPECT_EQ(f.field[field].size(), f.vertex_count());
    auto side = [&](std::size_t v, int d) { return f.position[3 * v + std::size_t(d)]; };
    auto top = [&](int i, int j, int d) {
      return s.position[3 * std::size_t(s.grid_index(i, j)) + std::size_t(d)];
    };
    // Faces in order: x = 0 (j, k), y = 0 (i, k), x = box_x, y = box_y, base (i, j).
    const std::size_t x0 = 0, y0 = face_y, x1 = face_y + face_x, y1 = 2 * face_y + face_x;
    for (int j = 0; j <= ny; ++j) {
      const std::size_t rim = std::size_t((nz - 1) * (ny + 1) + j);
      for (int d = 0; d < 3; ++d) {
        EXPECT_FLOAT_EQ(side(x0 + rim, d), top(0, j, d)) << "x = 0 rim meets the surface";
        EXPECT_FLOAT_EQ(side(x1 + rim, d), top(nx, j, d)) << "x = box_x rim meets the surface";
      }
      EXPECT_NEAR(side(x1 + rim, 0) - side(x0 + rim, 0), s.box_x, 1e-4);
    }
    for (int i = 0; i <= nx; ++i) {
      const std::size_t rim = std::size_t((nz - 1) * (nx + 1) + i);
      for (int d = 0; d < 3; ++d) {
        EXPECT_FLOAT_EQ(side(y0 + rim, d), top(i, 0, d));
        EXPECT_FLOAT_EQ(side(y1 + rim, d), top(i, ny, d));
      }
      EXPECT_FLOAT_EQ(side(y0 + std::size_t(i), 2), 0.0f) << "the bottom row sits on the base";
    }
    // Height is z minus the mean surface height, as on the surface.
    const auto& height = f.field[int(SurfaceField::kHeight)];
    for (std::size_t v = 0; v < f.vertex_count(); ++v)
      ASSERT_NEAR(height[v], side(v, 2) - s.mean_height, 1e-4);
  }
}

// In the homogeneous state every element carries the same stress and energy
// density, and the cut sides show exactly those values.
TEST(SideFaces, HomogeneousStateShowsItsUniformStressAndEnergy) {
  Simulation sim(testing::small_layer(8, 8, 4, 0.7, 0.0));
  const SurfaceSnapshot s = make_surface_snapshot(sim);
  const NeoHookean mat{1.0, 30.0};
  const double w = homogeneous_energy_density(mat, 0.7, 0.7);
  const auto& stress = s.sides.field[int(SurfaceField::kCompressiveStress)];
  const auto& energy = s.sides.field[int(SurfaceField::kEnergyDensity)];
  for (std::size_t v = 0; v < s.sides.vertex_count(); ++v) {
    ASSERT_NEAR(energy[v], w, 1e-5 * w);
    ASSERT_NEAR(stress[v], s.field[int(SurfaceField::kCompressiveStress)][0], 1e-4);
  }
  EXPECT_GT(stress[0], 0.1f) << "the layer is compressed";
}

}  // namespace
}  // namespace sulci
