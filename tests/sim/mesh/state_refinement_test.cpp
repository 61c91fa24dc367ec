#include "sim/mesh/state_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/contact/surface_intersections.h"
#include "sim/dynamics/simulation.h"
#include "sim/mesh/layer_mesh.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

Scenario layer(MeshKind kind, int nx, int ny, int nz, double lambda, double amplitude) {
  Scenario s = testing::small_layer(nx, ny, nz, lambda, amplitude);
  s.mesh.kind = kind;
  return s;
}

TEST(StateRefinement, MeshSpecKeepsTheBoxAndThickness) {
  for (MeshKind kind : {MeshKind::kRect, MeshKind::kHex})
    for (int factor = 2; factor <= 4; ++factor) {
      MeshSpec coarse;
      coarse.kind = kind;
      coarse.nx = 12;
      coarse.ny = 8;
      coarse.nz = 4;
      coarse.a = 0.5;
      const MeshSpec fine = refined_mesh_spec(coarse, factor);
      EXPECT_EQ(fine.nx, 12 * factor);
      EXPECT_EQ(fine.ny, 8 * factor);
      EXPECT_EQ(fine.nz, 3 * factor + 1);
      EXPECT_DOUBLE_EQ(fine.a, 0.5 / factor);
      const TetMesh c = build_layer_mesh(coarse), f = build_layer_mesh(fine);
      EXPECT_NEAR(c.box_x, f.box_x, 1e-12);
      EXPECT_NEAR(c.box_y, f.box_y, 1e-12);
      EXPECT_NEAR((c.nz - 1) * c.a, (f.nz - 1) * f.a, 1e-12);
    }
  // With sides set (in units of h) the box stays too.
  MeshSpec sided;
  sided.nx = 16;
  sided.ny = 16;
  sided.nz = 5;
  sided.side_x = 3.0;
  sided.side_y = 5.0;
  const TetMesh c = build_layer_mesh(sided), f = build_layer_mesh(refined_mesh_spec(sided, 3));
  EXPECT_NEAR(c.box_x, f.box_x, 1e-12);
  EXPECT_NEAR(c.box_y, f.box_y, 1e-12);
}

TEST(StateRefinement, FactorsOutsideTwoToFourAndMeshesTooLargeAreRefused) {
  MeshSpec m;
  for (int factor : {-1, 0, 1, 5}) try {
      refined_mesh_spec(m, factor);
      ADD_FAILURE() << "factor " << factor << " accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("allowed an integer from 2 to 4"), std::string::npos)
          << e.what();
    }
  Scenario s = testing::small_layer(16, 16, 5, 0.6);
  try {
    refined_scenario(s, 2, 1e6);
    ADD_FAILURE() << "a refinement beyond 1 MB of memory accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("needs about"), std::string::npos) << e.what();
  }
  // Counts past the scenario's limits are named by key.
  s.mesh.nx = 2048;
  try {
    refined_scenario(s, 4, 1e15);
    ADD_FAILURE() << "mesh.nx = 8192 accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.nx"), std::string::npos) << e.what();
  }
}

// (a) The homogeneous state of the coarse lattice is that of the fine one.
TEST(StateRefinement, HomogeneousStateRefinesToTheFineHomogeneousState) {
  for (MeshKind kind : {MeshKind::kRect, MeshKind::kHex})
    for (int factor : {2, 3}) {
      const Scenario coarse_s = layer(kind, 12, 8, 4, 0.6, 0.0);
      Simulation coarse(coarse_s);
      const Scenario fine_s = refined_scenario(coarse_s, factor, 1e15);
      Simulation fine(fine_s);
      fine.reset_homogeneous(false);
      const std::vector<double> x = refine_positions(coarse.mesh(), coarse.state().x, fine.mesh());
      ASSERT_EQ(x.size(), fine.state().x.size());
      double worst = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i)
        worst = std::max(worst, std::abs(x[i] - fine.state().x[i]));
      EXPECT_LE(worst, 1e-10) << "kind " << int(kind) << " factor " << factor;
    }
}

// (b) An affine displacement field is reproduced exactly away from the seam
// (across it, a field that is not periodic is not affine in one element).
TEST(StateRefinement, AffineDisplacementIsReproducedInsideTheBox) {
  for (MeshKind kind : {MeshKind::kRect, MeshKind::kHex}) {
    MeshSpec cm;
    cm.kind = kind;
    cm.nx = 12;
    cm.ny = 8;
    cm.nz = 4;
    const TetMesh coarse = build_layer_mesh(cm), fine = build_layer_mesh(refined_mesh_spec(cm, 2));
    Eigen::Matrix3d A;
    A << 0.02, -0.03, 0.05, 0.01, 0.04, -0.02, -0.03, 0.02, -0.1;
    const Eigen::Vector3d b(0.1, -0.2, 0.05);
    auto deform = [&](const std::vector<double>& rest) {
      std::vector<double> x(rest.size());
      for (std::size_t n = 0; n < rest.size() / 3; ++n) {
        const Eigen::Vector3d X(rest[3 * n], rest[3 * n + 1], rest[3 * n + 2]);
        const Eigen::Vector3d y = X + A * X + b;
        for (int d = 0; d < 3; ++d) x[3 * n + std::size_t(d)] = y[d];
      }
      return x;
    };
    const std::vector<double> x = refine_positions(coarse, deform(coarse.rest), fine);
    const std::vector<double> want = deform(fine.rest);
    int checked = 0;
    for (int n = 0; n < fine.num_nodes(); ++n) {
      // Away from the last column and row of elements, which straddle the seam.
      const double X = fine.rest[3 * std::size_t(n)], Y = fine.rest[3 * std::size_t(n) + 1];
      // (Offset rows: the seam's elements also reach half a column past x = 0.)
      if (X > coarse.box_x - 1.6 * coarse.dx || Y > coarse.box_y - 1.1 * coarse.dy ||
          (kind == MeshKind::kHex && X < 0.6 * coarse.dx))
        continue;
      ++checked;
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(x[3 * std::size_t(n) + std::size_t(d)],
                    want[3 * std::size_t(n) + std::size_t(d)], 1e-12)
            << "kind " << int(kind) << " node " << n;
    }
    EXPECT_GT(checked, fine.num_nodes() / 2);
  }
}

// (b') Any field of coarse nodal displacements, seam included: fine nodes on
// coarse nodes take their displacement, fine nodes halfway along a coarse
// x edge (the last one wrapping to column 0) the mean of its two ends.
TEST(StateRefinement, NodalDisplacementsAreInterpolatedAcrossTheSeam) {
  MeshSpec cm;
  cm.nx = 8;
  cm.ny = 6;
  cm.nz = 3;
  const TetMesh coarse = build_layer_mesh(cm), fine = build_layer_mesh(refined_mesh_spec(cm, 2));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<double> cx = coarse.rest;
  for (double& v : cx) v += u(rng);
  const std::vector<double> x = refine_positions(coarse, cx, fine);
  auto disp = [](const TetMesh& m, const std::vector<double>& p, int n, int d) {
    return p[3 * std::size_t(n) + std::size_t(d)] - m.rest[3 * std::size_t(n) + std::size_t(d)];
  };
  for (int k = 0; k < coarse.nz; ++k)
    for (int j = 0; j < coarse.ny; ++j)
      for (int i = 0; i < coarse.nx; ++i) {
        const int c0 = coarse.node_index(i, j, k),
                  c1 = coarse.node_index((i + 1) % coarse.nx, j, k);
        const int f0 = fine.node_index(2 * i, 2 * j, 2 * k),
                  fm = fine.node_index(2 * i + 1, 2 * j, 2 * k);
        for (int d = 0; d < 3; ++d) {
          EXPECT_NEAR(disp(fine, x, f0, d), disp(coarse, cx, c0, d), 1e-13);
          EXPECT_NEAR(disp(fine, x, fm, d),
                      0.5 * (disp(coarse, cx, c0, d) + disp(coarse, cx, c1, d)), 1e-13)
              << "edge from column " << i;
        }
      }
}

// (c) A perturbed layer (factor 2) and a sulcified one (factor 3, whose
// elements nest in the old ones on a rect lattice: the energy is kept)
// refine to states with no inverted element and a surface that does not
// pass through itself.
TEST(StateRefinement, PerturbedAndSulcifiedStatesRefineWithoutInversionOrIntersection) {
  const Scenario s = testing::small_layer(24, 24, 7, 0.54, 0.02);
  Simulation coarse(s);
  for (const auto& [steps, factor] : {std::pair{1000, 2}, {3000, 3}}) {
    coarse.advance(steps - coarse.step_count());
    const Diagnostics d = coarse.diagnostics();
    if (factor == 3) {
      ASSERT_GT(d.contacts, 20) << "the layer must have sulcified";
    }
    ASSERT_EQ(count_surface_intersections(coarse.mesh(), coarse.state().x.data()), 0);
    const Scenario fine_s = refined_scenario(coarse.scenario_at_current_stretch(), factor, 1e15);
    const TetMesh fine = build_layer_mesh(fine_s.mesh);
    const std::vector<double> x = refine_positions(coarse.mesh(), coarse.state().x, fine);
    EXPECT_EQ(count_inverted_elements(fine, x.data()), 0) << "factor " << factor;
    EXPECT_EQ(count_surface_intersections(fine, x.data()), 0) << "factor " << factor;
    Simulation refined(fine_s);
    DynamicState state = refined.state();
    state.x = x;
    refined.restore(state);
    const Diagnostics r = refined.diagnostics();
    EXPECT_EQ(r.inverted, 0);
    const double tolerance = factor == 3 ? 1e-9 : 1e-3;
    EXPECT_NEAR(r.energy / r.energy_ref, d.energy / d.energy_ref, tolerance) << "factor " << factor;
  }
}

// The intersection count finds a surface that passes through itself (a
// layer folded without contact) and nothing between nearly coplanar
// triangles apart in their plane, as a refined surface has.
// A rect mesh of n x n x 2 nodes: one layer of cubes.
TetMesh one_layer_mesh(int n) {
  MeshSpec spec;
  spec.nx = spec.ny = n;
  spec.nz = 2;
  return build_layer_mesh(spec);
}

TEST(StateRefinement, SurfaceIntersectionsAreCountedOnlyWhereTheyAre) {
  Scenario s = testing::small_layer(24, 24, 7, 0.54, 0.02);
  s.contact.enabled = false;
  Simulation folded(s);
  folded.advance(3000);
  EXPECT_GT(count_surface_intersections(folded.mesh(), folded.state().x.data()), 0);
  // A tilted, gently waved surface: neighbouring triangles nearly coplanar.
  const TetMesh m = one_layer_mesh(12);
  std::vector<double> x = m.rest;
  for (std::size_t n = 0; n < x.size() / 3; ++n)
    x[3 * n + 2] += 1e-3 * std::sin(2 * M_PI * x[3 * n] / m.box_x) + 0.37 * x[3 * n + 1] / m.box_y;
  EXPECT_EQ(count_surface_intersections(m, x.data()), 0);
}

TEST(StateRefinement, InvertedElementsAreCounted) {
  const TetMesh m = one_layer_mesh(4);
  std::vector<double> x = m.rest;
  EXPECT_EQ(count_inverted_elements(m, x.data()), 0);
  // A top node pushed far below the base turns its elements inside out.
  x[3 * std::size_t(m.first_surface_node()) + 2] = -5.0;
  EXPECT_GT(count_inverted_elements(m, x.data()), 0);
}

}  // namespace
}  // namespace sulci
