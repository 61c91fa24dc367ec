// The fast cube kernel against the double-precision reference pass.
#include "sim/elastic/cube_kernel.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "sim/core/random.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"
#include "tests/sim/thread_runs.h"

namespace sulci {
namespace {

struct Case {
  TetMesh mesh;
  GrownShapes shapes;
  std::vector<double> x;
};

// A rough layer at the stretches given, every node moved up to `noise`.
Case rough_layer(int nx, int ny, int nz, double lx, double ly, double noise, double box_x = 0.0,
                 double box_y = 0.0, bool hex = false) {
  Case c{hex ? build_hex_prism_lattice(nx, ny, nz, 1.0, box_x, box_y)
             : build_rect_lattice(nx, ny, nz, 1.0, box_x, box_y),
         {},
         {}};
  c.shapes = grow_shapes(c.mesh, Eigen::Vector3d(1.0 / lx, 1.0 / ly, 1.0));
  c.x = c.mesh.rest;
  SplitMix64 rng(7);
  for (std::size_t n = 3 * std::size_t(c.mesh.first_free_node()); n < c.x.size(); ++n)
    c.x[n] += noise * rng.symmetric();
  return c;
}

// Small and wide rows (partly filled vectors, several per row), a box that
// is not nx by ny, and one far from the origin (float offsets keep precision).
// The hexagonal prism lattice the same way (nx a multiple of 3, ny even).
struct Layout {
  int nx, ny, nz;
  double box_x, box_y;
  bool hex = false;
};
constexpr Layout kLayouts[] = {
    {8, 6, 5, 0.0, 0.0},        {34, 10, 6, 0.0, 0.0},      {20, 8, 4, 30.0, 6.0},
    {96, 4, 4, 0.0, 0.0},       {6, 4, 4, 0.0, 0.0, true},  {30, 8, 5, 0.0, 0.0, true},
    {9, 6, 4, 12.0, 7.0, true}, {96, 4, 3, 0.0, 0.0, true}, {51, 10, 6, 0.0, 0.0, true}};

TEST(CubeKernel, ForcesMatchTheReferencePassToSinglePrecision) {
  for (const Layout& lay : kLayouts)
    for (auto [lx, ly, noise] : {std::tuple{0.54, 0.54, 0.2}, {0.8, 0.6, 0.2}, {1.0, 1.0, 0.05}}) {
      Case c = rough_layer(lay.nx, lay.ny, lay.nz, lx, ly, noise, lay.box_x, lay.box_y, lay.hex);
      const NeoHookean mat{1.0, 30.0};
      std::vector<double> ref(c.x.size(), 0.0), fast(c.x.size(), 0.0);
      ElasticParams params{mat, 0.0};
      const auto inv_ref = add_elastic_forces(c.mesh, c.shapes, params, c.x.data(), nullptr,
                                              ref.data(), nullptr, nullptr);
      CubeKernel kernel(c.mesh);
      kernel.set_shapes(c.shapes, mat);
      const auto inv_fast = kernel.add_forces(c.x.data(), fast.data());
      EXPECT_EQ(inv_fast, inv_ref);
      double scale = 0.0, worst = 0.0;
      for (std::size_t i = 0; i < ref.size(); ++i) scale = std::max(scale, std::abs(ref[i]));
      for (std::size_t i = 0; i < ref.size(); ++i)
        worst = std::max(worst, std::abs(fast[i] - ref[i]));
      EXPECT_GT(scale, 1.0);
      EXPECT_LT(worst, 5e-6 * scale) << (lay.hex ? "hex " : "rect ") << lay.nx << " x " << lay.ny
                                     << " x " << lay.nz << ", lambda " << lx << "," << ly;
    }
}

// A cube's four corner tetrahedra have edges along x, y and z (grown or
// not, in a box that is not square): the kernel orders their corners so
// and takes the diagonal path; the central one and the prisms' do not.
TEST(CubeKernel, CornerTetrahedraTakeTheDiagonalPath) {
  const NeoHookean mat{1.0, 30.0};
  Case rect = rough_layer(20, 8, 4, 0.6, 0.8, 0.0, 30.0, 6.0);
  CubeKernel cubes(rect.mesh);
  cubes.set_shapes(rect.shapes, mat);
  EXPECT_EQ(cubes.diagonal_tets(), 2 * 4);
  Case hex = rough_layer(30, 8, 5, 0.6, 0.8, 0.0, 0.0, 0.0, true);
  CubeKernel prisms(hex.mesh);
  prisms.set_shapes(hex.shapes, mat);
  EXPECT_EQ(prisms.diagonal_tets(), 0);
}

TEST(CubeKernel, InvertedElementsAreCountedAndGetNoForce) {
  Case c = rough_layer(6, 6, 4, 0.8, 0.8, 0.0);
  const int n = c.mesh.node_index(2, 2, 2);
  c.x[3 * std::size_t(n) + 2] -= 2.5;  // through the layer below
  const NeoHookean mat{1.0, 30.0};
  std::vector<double> ref(c.x.size(), 0.0), fast(c.x.size(), 0.0);
  const auto inv_ref = add_elastic_forces(c.mesh, c.shapes, ElasticParams{mat, 0.0}, c.x.data(),
                                          nullptr, ref.data(), nullptr, nullptr);
  CubeKernel kernel(c.mesh);
  kernel.set_shapes(c.shapes, mat);
  EXPECT_GT(inv_ref, 0);
  EXPECT_EQ(kernel.add_forces(c.x.data(), fast.data()), inv_ref);
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(fast[i] - ref[i]));
  EXPECT_LT(worst, 1e-3);
}

TEST(CubeKernel, OneAndTwoThreadsGiveBitIdenticalRuns) {
  Scenario s = testing::small_layer(16, 12, 5, 0.54, 1e-2);
  s.dynamics.kernel = ForceKernel::kFast;
  const auto a = testing::run_with_threads(s, 1, 200).state.x,
             b = testing::run_with_threads(s, 2, 200).state.x;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(CubeKernel, FastRunsFollowTheReferenceAndRelaxToTheSameEnergy) {
  Scenario s = testing::small_layer(8, 8, 5, 0.8, 0.2);
  Scenario f = s;
  f.dynamics.kernel = ForceKernel::kFast;
  Simulation a(s), b(f);
  a.advance(2000);
  b.advance(2000);
  const Diagnostics da = a.diagnostics(), db = b.diagnostics();
  EXPECT_NEAR(db.energy / db.energy_ref, da.energy / da.energy_ref, 1e-6);
  EXPECT_NEAR(db.energy / db.energy_ref, 1.0, 1e-4);
}

TEST(CubeKernel, RefusedWhereItDoesNotApply) {
  TetMesh odd = build_rect_lattice(8, 8, 4, 1.0);
  odd.tets.pop_back();  // no longer whole cubes
  EXPECT_THROW(CubeKernel{odd}, std::invalid_argument);
  Scenario v = testing::small_layer(8, 8, 4, 0.8, 0.0);
  v.dynamics.kernel = ForceKernel::kFast;
  v.material.eta = 0.1;
  EXPECT_NO_THROW(validate(v)) << "viscosity has its fast pass";
  v.mesh.kind = MeshKind::kHex;
  v.mesh.nx = 9;
  v.mesh.ny = 6;
  EXPECT_NO_THROW(validate(v)) << "so has the hexagonal mesh";
}

TEST(CubeKernel, AutoTakesTheFastPassOnBothLattices) {
  Scenario s = testing::small_layer(8, 8, 4, 0.8, 0.0);
  ASSERT_EQ(s.dynamics.kernel, ForceKernel::kAuto) << "auto is the default";
  Simulation rect(s);
  EXPECT_TRUE(rect.uses_fast_kernel());
  s.material.eta = 0.1;
  rect.update_parameters(s);  // viscosity on: still the fast pass
  EXPECT_TRUE(rect.uses_fast_kernel());
  Scenario h = testing::small_layer(9, 6, 4, 0.8, 0.0);
  h.mesh.kind = MeshKind::kHex;
  EXPECT_TRUE(Simulation(h).uses_fast_kernel());
  s.dynamics.kernel = ForceKernel::kReference;
  EXPECT_FALSE(Simulation(s).uses_fast_kernel());
  h.dynamics.kernel = ForceKernel::kReference;
  EXPECT_FALSE(Simulation(h).uses_fast_kernel());
}

// The hexagonal lattice's fast runs: the same bits on 1 and 2 threads, and
// close to the reference run from the same noise, viscous or not.
TEST(CubeKernel, HexFastRunsAreDeterministicAndFollowTheReference) {
  for (const double eta : {0.0, 0.5}) {
    Scenario s = testing::small_layer(12, 8, 5, 0.6, 0.05);
    s.mesh.kind = MeshKind::kHex;
    s.material.eta = eta;
    Scenario r = s;
    r.dynamics.kernel = ForceKernel::kReference;
    const auto a = testing::run_with_threads(s, 1, 300).state.x,
               b = testing::run_with_threads(s, 2, 300).state.x,
               ref = testing::run_with_threads(r, 2, 300).state.x;
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << "eta " << eta;
    double worst = 0.0, moved = 0.0;
    const Simulation start(s);
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst = std::max(worst, std::abs(a[i] - ref[i]));
      moved = std::max(moved, std::abs(ref[i] - start.state().x[i]));
    }
    EXPECT_GT(moved, 1e-3) << "the runs must move to be compared";
    EXPECT_LT(worst, 1e-4) << "eta " << eta;
  }
}

// The viscous stress eta sym(Fdot F^-1) of random velocities on a rough
// layer: the fast pass's elastic plus viscous forces against the
// reference pass's, to the same single-precision tolerance.
TEST(CubeKernel, ViscousForcesMatchTheReferencePass) {
  for (const Layout& lay : kLayouts)
    for (const double eta : {0.05, 2.0}) {
      Case c = rough_layer(lay.nx, lay.ny, lay.nz, 0.6, 0.7, 0.2, lay.box_x, lay.box_y, lay.hex);
      std::vector<double> v(c.x.size(), 0.0);
      SplitMix64 rng(11);
      for (std::size_t n = 3 * std::size_t(c.mesh.first_free_node()); n < v.size(); ++n)
        v[n] = rng.symmetric();
      const NeoHookean mat{1.0, 30.0};
      std::vector<double> ref(c.x.size(), 0.0), elastic(c.x.size(), 0.0), fast(c.x.size(), 0.0);
      add_elastic_forces(c.mesh, c.shapes, ElasticParams{mat, eta}, c.x.data(), v.data(),
                         ref.data(), nullptr, nullptr);
      add_elastic_forces(c.mesh, c.shapes, ElasticParams{mat, 0.0}, c.x.data(), nullptr,
                         elastic.data(), nullptr, nullptr);
      CubeKernel kernel(c.mesh);
      kernel.set_shapes(c.shapes, mat, eta);
      kernel.add_forces(c.x.data(), fast.data(), v.data());
      double scale = 0.0, viscous = 0.0, worst = 0.0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        scale = std::max(scale, std::abs(ref[i]));
        viscous = std::max(viscous, std::abs(ref[i] - elastic[i]));
        worst = std::max(worst, std::abs(fast[i] - ref[i]));
      }
      EXPECT_GT(viscous, 0.01 * eta) << "the viscous part must be there to be checked";
      EXPECT_LT(worst, 5e-6 * scale)
          << (lay.hex ? "hex " : "rect ") << lay.nx << " x " << lay.ny << ", eta " << eta;
    }
}

// A viscous run on the fast pass follows the reference one and is the same
// bits on 1 and 2 threads.
TEST(CubeKernel, ViscousFastRunsFollowTheReferenceAndAreDeterministic) {
  Scenario s = testing::small_layer(16, 12, 5, 0.6, 0.05);
  s.material.eta = 0.5;
  Scenario r = s;
  r.dynamics.kernel = ForceKernel::kReference;
  const auto a = testing::run_with_threads(s, 1, 300).state.x,
             b = testing::run_with_threads(s, 2, 300).state.x,
             ref = testing::run_with_threads(r, 2, 300).state.x;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - ref[i]));
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace sulci
