// The mold: its pattern geometry, forces = -dE/dx, and molded patterns that
// persist after release.
#include "sim/contact/mold_stamp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/dynamics/simulation.h"
#include "sim/mesh/tet_mesh.h"
#include "sim/protocol/protocol_runner.h"

namespace sulci {
namespace {

// The stamp of `spec` on mesh m of bulk modulus K, through the scenario's
// own unit conversion.
MoldGeometry geometry(const MoldSpec& spec, const TetMesh& m, double K) {
  Scenario s;
  s.mold = spec;
  s.mesh.nz = m.nz;
  s.mesh.a = m.a;
  s.material.K = K;
  return mold_geometry(s);
}

TEST(MoldStamp, SquarePatternHasTwoHorizontalAndTwoVerticalIsPerCell) {
  const TetMesh m = build_rect_lattice(48, 48, 9, 1.0);
  MoldSpec spec;
  spec.pattern = MoldPattern::kSquare;
  spec.spacing = 3.0;  // 24 a: a 48 a box holds 2 x 2 cells
  const MoldStamp stamp(geometry(spec, m, 30.0), m, 8.0);
  ASSERT_EQ(stamp.cells_x(), 2);
  ASSERT_EQ(stamp.cells_y(), 2);
  ASSERT_EQ(stamp.segments().size(), 16u);
  int horizontal = 0, vertical = 0;
  for (const MoldSegment& s : stamp.segments()) {
    const Eigen::Vector2d e = s.q - s.p;
    EXPECT_NEAR(e.norm(), 2 * spec.arm * 12.0, 1e-12);
    horizontal += std::abs(e.y()) < 1e-12;
    vertical += std::abs(e.x()) < 1e-12;
  }
  EXPECT_EQ(horizontal, 8);
  EXPECT_EQ(vertical, 8);
  // The underside: a ridge of full depth on a line, the flat top away from it.
  const MoldSegment& s = stamp.segments()[0];
  const Eigen::Vector2d mid = 0.5 * (s.p + s.q);
  EXPECT_NEAR(stamp.underside(mid.x(), mid.y(), nullptr), 8.0 - spec.depth * 8.0, 1e-12);
  EXPECT_NEAR(stamp.underside(mid.x(), mid.y() + spec.width + 0.1, nullptr), 8.0, 1e-12);
}

TEST(MoldStamp, HexPatternHasYsWithArmsAt120Degrees) {
  const TetMesh m = build_rect_lattice(16, 28, 9, 1.0, 16.0, 16.0 * std::sqrt(3.0));
  MoldSpec spec;
  spec.pattern = MoldPattern::kHex;
  const MoldStamp stamp(geometry(spec, m, 30.0), m, 8.0);
  ASSERT_EQ(stamp.segments().size(), 6u);  // two Y's
  for (int y = 0; y < 2; ++y)
    for (int k = 0; k < 3; ++k) {
      const MoldSegment& a = stamp.segments()[3 * y + k];
      const MoldSegment& b = stamp.segments()[3 * y + (k + 1) % 3];
      EXPECT_LT((a.p - b.p).norm(), 1e-12);  // arms share the centre
      const double c = (a.q - a.p).normalized().dot((b.q - b.p).normalized());
      EXPECT_NEAR(c, -0.5, 1e-12);
    }
}

TEST(MoldStamp, ForcesAreMinusGradientOfTheStampEnergy) {
  const TetMesh m = build_rect_lattice(16, 28, 5, 1.0, 16.0, 16.0 * std::sqrt(3.0));
  MoldSpec spec;
  spec.pattern = MoldPattern::kHex;
  spec.width = 3.0;
  const MoldStamp stamp(geometry(spec, m, 30.0), m, 3.0);
  std::vector<double> x = m.rest;
  // Surface nodes lifted and moved off the pattern's symmetry lines (where
  // the distance to the nearest ridge has kinks).
  for (int n = m.first_surface_node(); n < m.num_nodes(); ++n) {
    x[3 * n + 0] += 0.31 * std::sin(1.3 * n);
    x[3 * n + 1] += 0.29 * std::cos(1.7 * n);
    x[3 * n + 2] += 0.3 * std::sin(0.7 * n);
  }
  std::vector<double> f(x.size(), 0.0);
  stamp.add_forces(x.data(), f.data());
  int checked = 0;
  for (int n = m.first_surface_node(); n < m.num_nodes(); n += 7) {
    Eigen::Vector2d g;
    const double z = stamp.underside(x[3 * n], x[3 * n + 1], &g);
    if (x[3 * n + 2] <= z + 1e-3 || g.norm() == 0.0) continue;  // only nodes pressed on a flank
    for (int d = 0; d < 3; ++d) {
      const double h = 1e-6;
      std::vector<double> p = x, q = x, scratch(x.size(), 0.0);
      p[3 * n + d] += h;
      q[3 * n + d] -= h;
      const double ep = stamp.add_forces(p.data(), scratch.data());
      const double eq = stamp.add_forces(q.data(), scratch.data());
      EXPECT_NEAR(f[3 * n + d], -(ep - eq) / (2 * h), 1e-5 * (1 + std::abs(f[3 * n + d])))
          << n << " " << d;
    }
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(MoldStamp, PatternsThatCannotFitAreRefused) {
  Scenario s;
  s.mesh.nx = s.mesh.ny = 16;
  s.mesh.nz = 5;
  s.mold.pattern = MoldPattern::kSquare;
  s.mold.spacing = 0.5;  // 2 a cells against a 2 a ridge half-width
  Simulation sim(s);
  EXPECT_THROW(sim.press_mold(), ScenarioError);
  s.mold.pattern = MoldPattern::kNone;
  s.protocol.kind = ProtocolKind::kMold;
  EXPECT_THROW(validate(s), ScenarioError);
}

// The paper's Fig. 2: patterns imprinted on a layer at lambda = 0.54 persist
// once the mold is released. One unit cell each, 8 element layers, relaxed
// with FIRE: under the damped dynamics 1500 steps after release leave the
// hexagonal cell still in flux (2 Y, 2 I or 1 + 1 for a 0.1 % change of
// the time step), while FIRE settles every such variant on the two Y's.
// a_h = 2.5 h is near this cell's optimum (docs/reproduction.md, Fig. 2c).
Scenario molded(const char* pattern) {
  Scenario s;
  const bool hex = std::string(pattern) == "hex";
  s.mesh.nx = hex ? 16 : 24;
  s.mesh.ny = hex ? 28 : 24;
  s.mesh.nz = 9;
  s.mesh.side_x = hex ? 2.5 : 3.0;  // a_h = 2.5 h, a_s = 3 h
  s.mesh.side_y = hex ? 2.5 * std::sqrt(3.0) : 3.0;
  s.load.lambda_x = s.load.lambda_y = 0.54;
  s.perturbation.amplitude = 0.0;
  s.dynamics.integrator = Integrator::kFire;
  s.dynamics.kernel = ForceKernel::kAuto;
  s.protocol.kind = ProtocolKind::kMold;
  s.protocol.mold_steps = 1200;
  s.protocol.max_steps = 4000;
  s.mold.pattern = hex ? MoldPattern::kHex : MoldPattern::kSquare;
  s.run.steps = 100000;
  return s;
}

SulcusCounts run_protocol(Simulation& sim) {
  ProtocolRunner p(sim);
  while (!p.done(sim)) p.after_step(sim, sim.advance(1));
  EXPECT_EQ(sim.mold(), nullptr);
  return count_sulci(sim);
}

TEST(MoldedPattern, HexagonalYsKeepTheirTripleJunctionsAfterRelease) {
  Simulation sim(molded("hex"));
  const SulcusCounts n = run_protocol(sim);
  EXPECT_EQ(n.Y, 2) << "I " << n.I << " networks " << n.networks << " junctions " << n.junctions;
  EXPECT_EQ(n.I, 0);
  const Diagnostics d = sim.diagnostics();
  EXPECT_LT(d.energy / d.energy_ref, 0.97);
}

// I's are stable on the weakly compressed side (paper: lambda >~ 0.61; on
// this 8-layer cell they unfold by 0.63, and at 0.54 they grow into T's).
TEST(MoldedPattern, SquareLatticeKeepsFourIsOfAlternatingOrientationAfterRelease) {
  Scenario s = molded("square");
  s.load.lambda_x = s.load.lambda_y = 0.6;
  Simulation sim(s);
  const SulcusCounts n = run_protocol(sim);
  EXPECT_EQ(n.I, 4) << "Y " << n.Y << " networks " << n.networks;
  EXPECT_EQ(n.junctions, 0);
}

}  // namespace
}  // namespace sulci
