// The hexagonal prism mesh gets the rectangular mesh's tests: structure,
// symmetry, exact homogeneous state, finite differences, determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "sim/core/homogeneous_state.h"
#include "sim/dynamics/simulation.h"
#include "sim/mesh/layer_mesh.h"
#include "sim/mesh/tet_mesh.h"
#include "tests/sim/mesh_checks.h"
#include "tests/sim/test_scenarios.h"
#include "tests/sim/thread_runs.h"

namespace sulci {
namespace {

using NodeSet = std::array<int, 4>;

std::set<NodeSet> tet_node_sets(const TetMesh& m, int (*map)(const TetMesh&, int) = nullptr) {
  std::set<NodeSet> s;
  for (const Tet& t : m.tets) {
    NodeSet n{};
    for (int v = 0; v < 4; ++v) n[v] = map ? map(m, t.node[v]) : t.node[v];
    std::sort(n.begin(), n.end());
    s.insert(n);
  }
  return s;
}

Scenario hex_layer(int nx, int ny, int nz, double lambda, double amplitude) {
  Scenario s = testing::small_layer(nx, ny, nz, lambda, amplitude);
  s.mesh.kind = MeshKind::kHex;
  return s;
}

TEST(HexPrismMesh, CountsVolumeAndShapesMatchTheTriangularLattice) {
  const TetMesh m = build_hex_prism_lattice(6, 4, 4, 1.0);
  EXPECT_EQ(m.tets.size(), 6u * 6 * 4 * 3);  // two prisms per node, three tets each
  EXPECT_EQ(m.surface.size(), 2u * 6 * 4);
  EXPECT_DOUBLE_EQ(m.box_x, 6.0);
  EXPECT_NEAR(m.box_y, 4.0 * std::sqrt(3.0) / 2.0, 1e-12);
  double volume = 0.0;
  for (const Tet& t : m.tets) {
    const double v = m.shapes[t.shape].determinant() / 6.0;
    ASSERT_GT(v, 0.0);
    volume += v;
    // Every shape is what its unwrapped vertices span.
    Eigen::Matrix3d ds;
    const Eigen::Vector3d p0 =
        Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * t.node[0]]) + image_offset(m, t.image, 0);
    for (int k = 1; k < 4; ++k)
      ds.col(k - 1) = Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * t.node[k]]) +
                      image_offset(m, t.image, k) - p0;
    ASSERT_LT((ds - m.shapes[t.shape]).norm(), 1e-12);
    // Edges of the lattice: in-plane edges have length a, vertical ones a, diagonals sqrt(2) a.
    for (int k = 0; k < 3; ++k) EXPECT_LE(ds.col(k).norm(), std::sqrt(2.0) + 1e-9);
  }
  EXPECT_NEAR(volume, m.volume, 1e-9);
  EXPECT_NEAR(m.volume, m.box_x * m.box_y * 3.0, 1e-12);
}

TEST(HexPrismMesh, FacesAreSharedByTwoTetsExceptTopAndBottom) {
  testing::expect_faces_shared_except_top_and_bottom(build_hex_prism_lattice(6, 4, 4, 1.0));
}

TEST(HexPrismMesh, BatchesOfOneColourShareNoNodeAndSurfaceTilesTheTop) {
  const TetMesh m = build_hex_prism_lattice(9, 6, 4, 1.0);
  EXPECT_EQ(m.color_start.back(), m.num_batches());
  for (int c = 0; c < m.num_colors(); ++c) {
    std::set<int> seen;
    for (int b = m.color_start[c]; b < m.color_start[c + 1]; ++b) {
      std::set<int> mine;
      for (int t = m.batch_start[b]; t < m.batch_start[b + 1]; ++t)
        for (int n : m.tets[t].node) mine.insert(n);
      for (int n : mine) EXPECT_TRUE(seen.insert(n).second) << "colour " << c << " node " << n;
    }
  }
  testing::expect_surface_tiles_top_counter_clockwise(m);
}

// Reflections across lattice lines keep the three-colouring, so the mesh is
// mirror-symmetric across a row (y -> -y) and, with successive layers
// mirrored, across the mid-plane.
TEST(HexPrismMesh, MeshIsSymmetricUnderReflectionsAcrossARowAndTheMidPlane) {
  const TetMesh m = build_hex_prism_lattice(6, 8, 5, 1.0);
  const auto original = tet_node_sets(m);
  EXPECT_EQ(tet_node_sets(m,
                          [](const TetMesh& t, int n) {
                            const int i = n % t.nx, j = (n / t.nx) % t.ny, k = n / (t.nx * t.ny);
                            return t.node_index(i, (t.ny - j) % t.ny, k);
                          }),
            original);
  EXPECT_EQ(tet_node_sets(m,
                          [](const TetMesh& t, int n) {
                            const int i = n % t.nx, j = (n / t.nx) % t.ny, k = n / (t.nx * t.ny);
                            return t.node_index(i, j, t.nz - 1 - k);
                          }),
            original);
}

TEST(HexPrismMesh, CountsThatCannotCloseAreRefusedWithTheReason) {
  try {
    build_hex_prism_lattice(8, 6, 3, 1.0);
    FAIL() << "nx = 8 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multiple of 3"), std::string::npos);
  }
  EXPECT_THROW(build_hex_prism_lattice(9, 5, 3, 1.0), std::invalid_argument);
  // An odd multiple of 3 closes: the scenario accepts it.
  EXPECT_NO_THROW(Simulation(hex_layer(9, 6, 3, 0.6, 0.0)));
  try {
    Simulation sim(hex_layer(8, 6, 3, 0.6, 0.0));
    FAIL() << "scenario with nx = 8 accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.nx = 8"), std::string::npos);
  }
}

TEST(HexPrismMesh, HomogeneousStateIsInEquilibriumWithTheAnalyticEnergy) {
  for (auto [lx, ly] : {std::pair{0.54, 0.54}, {0.7, 0.9}, {1.1, 0.8}}) {
    Scenario s = hex_layer(6, 6, 5, 1.0, 0.0);
    s.load.lambda_x = lx;
    s.load.lambda_y = ly;
    Simulation sim(s);
    const Diagnostics d = sim.diagnostics();
    const double volume = sim.mesh().volume / (lx * ly);
    EXPECT_NEAR(d.energy / (homogeneous_energy_density(NeoHookean{1.0, 30.0}, lx, ly) * volume),
                1.0, 1e-9);
    const auto& f = sim.evaluate_forces();
    double worst = 0.0;
    for (std::size_t i = 3 * std::size_t(sim.mesh().first_free_node()); i < f.size(); ++i)
      worst = std::max(worst, std::abs(f[i]));
    EXPECT_LT(worst, 1e-8);
  }
}

TEST(HexPrismMesh, MeshForcesAreMinusGradientOfTotalEnergyAcrossTheSeam) {
  Simulation sim(hex_layer(6, 4, 4, 0.7, 0.3));
  const auto& m = sim.mesh();
  testing::expect_forces_are_minus_energy_gradient(
      sim,
      {m.node_index(0, 1, 1), m.node_index(5, 0, 2), m.node_index(5, 3, 3), m.node_index(2, 2, 1)});
}

// The mesh's mirror symmetry, to rounding: 1e-10 on the double-precision
// reference pass, single-precision rounding (which is not mirrored) on the fast one.
TEST(HexPrismMesh, MirroredPerturbationAcrossARowGivesTheMirroredResult) {
  for (const ForceKernel kernel : {ForceKernel::kReference, ForceKernel::kFast}) {
    Scenario s = hex_layer(6, 6, 4, 0.6, 0.05);
    s.dynamics.kernel = kernel;
    Simulation a(s);
    const TetMesh& m = a.mesh();
    auto mirror = [&](int n) {
      const int i = n % m.nx, j = (n / m.nx) % m.ny, k = n / (m.nx * m.ny);
      return m.node_index(i, (m.ny - j) % m.ny, k);
    };
    DynamicState sb = a.state();
    const DynamicState sa = a.state();
    for (int n = 0; n < m.num_nodes(); ++n) {
      const int to = mirror(n), j = (n / m.nx) % m.ny;
      for (int d = 0; d < 3; ++d) sb.x[3 * to + d] = sa.x[3 * n + d];
      sb.x[3 * to + 1] = (j == 0 ? 0.0 : m.box_y) - sa.x[3 * n + 1];
    }
    Simulation b(s);
    a.advance(300);
    b.restore(sb);
    b.advance(300);
    double worst = 0.0, moved = 0.0;
    for (int n = 0; n < m.num_nodes(); ++n) {
      const int to = mirror(n), j = (n / m.nx) % m.ny;
      worst = std::max(worst, std::abs(b.state().x[3 * to + 2] - a.state().x[3 * n + 2]));
      worst = std::max(worst, std::abs(b.state().x[3 * to + 1] -
                                       ((j == 0 ? 0.0 : m.box_y) - a.state().x[3 * n + 1])));
      moved = std::max(moved, std::abs(a.state().x[3 * n + 2] - sa.x[3 * n + 2]));
    }
    EXPECT_GT(moved, 1e-4);
    EXPECT_LT(worst, kernel == ForceKernel::kReference ? 1e-10 : 1e-5);
  }
}

TEST(HexPrismMesh, OneAndTwoThreadsGiveBitIdenticalResults) {
  const Scenario s = hex_layer(12, 10, 5, 0.54, 1e-2);
  const testing::ThreadRun one = testing::run_with_threads(s, 1, 200),
                           two = testing::run_with_threads(s, 2, 200);
  const std::vector<double>&x1 = one.state.x, &x2 = two.state.x;
  const double e1 = one.diagnostics.energy, e2 = two.diagnostics.energy;
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), x1.size() * sizeof(double)), 0);
  EXPECT_EQ(e1, e2);
}

// A unit cell's side is set apart from its node count: the box follows
// mesh.side_x/side_y (in h) and the homogeneous state stays exact.
TEST(UnitCell, BoxSidesInUnitsOfThicknessScaleTheLatticeAndKeepTheHomogeneousState) {
  for (const MeshKind kind : {MeshKind::kRect, MeshKind::kHex}) {
    Scenario s = testing::small_layer(12, 12, 5, 0.6, 0.0);
    s.mesh.kind = kind;
    s.mesh.side_x = 2.5;
    s.mesh.side_y = 2.5 * std::sqrt(3.0);
    Simulation sim(s);
    const TetMesh& m = sim.mesh();
    EXPECT_NEAR(m.box_x, 2.5 * 4.0, 1e-12) << mode_name(kind);
    EXPECT_NEAR(m.box_y, 2.5 * std::sqrt(3.0) * 4.0, 1e-12) << mode_name(kind);
    EXPECT_NEAR(m.dx, m.box_x / 12, 1e-12);
    const Diagnostics d = sim.diagnostics();
    EXPECT_NEAR(d.energy / d.energy_ref, 1.0, 1e-9) << mode_name(kind);
    EXPECT_NEAR(d.energy_ref,
                homogeneous_energy_density(NeoHookean{1.0, 30.0}, 0.6, 0.6) * m.volume / 0.36,
                1e-9);
  }
}

}  // namespace
}  // namespace sulci
