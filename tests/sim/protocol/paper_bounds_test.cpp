// Reduced versions of the paper's experiments with bounds that broken
// physics would fail (issue: analysis and the reproduction report). The
// full-size runs and their numbers are in docs/reproduction.md.
#include <gtest/gtest.h>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/analysis/surface_analysis.h"
#include "sim/dynamics/simulation.h"
#include "sim/protocol/protocol_runner.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

// A layer sulcified at lambda = 0.54 from noise `amplitude` (seed 1), then
// unloaded in steps of 0.02 up to `target`, each stage capped at 1000 steps.
std::vector<ProtocolPoint> unload_from_054(int nx, int ny, int nz, double amplitude, int hold_steps,
                                           double target) {
  Scenario s = testing::small_layer(nx, ny, nz, 0.54, amplitude);
  s.perturbation.seed = 1;
  s.dynamics.kernel = ForceKernel::kFast;
  s.protocol.kind = ProtocolKind::kRamp;
  s.protocol.hold_steps = hold_steps;
  s.protocol.target = target;
  s.protocol.increment = 0.02;
  s.protocol.tolerance = 1e-3;
  s.protocol.max_steps = 1000;
  Simulation sim(s);
  ProtocolRunner runner(sim);
  while (!runner.done(sim)) runner.after_step(sim, sim.advance(1));
  return runner.points();
}

// Fig. 1 / supplement: a small layer sulcified at lambda = 0.54 and unloaded
// in steps of 0.02 unfolds between lambda = 0.68 and 0.78 (paper: 0.729 at
// h = 40 a; this layer has h = 8 a), and is back on the homogeneous state
// once unfolded.
TEST(PaperBounds, SmallLayerUnloadedFrom054UnfoldsBetween068And078) {
  const std::vector<ProtocolPoint> points = unload_from_054(24, 24, 9, 0.1, 4000, 0.80);
  ASSERT_EQ(points.size(), 14u);
  const ProtocolPoint& first = points.front();
  EXPECT_GT(first.state.contacts, 0);
  EXPECT_GT(first.state.sulci.I + first.state.sulci.Y + first.state.sulci.networks, 0);
  EXPECT_LT(first.state.energy / first.state.energy_ref, 0.98);
  double unfolded = 0.0;
  for (const ProtocolPoint& p : points)
    if (p.state.contacts == 0 && p.state.sulci.I + p.state.sulci.Y + p.state.sulci.networks == 0) {
      unfolded = p.state.lambda_x;
      break;
    }
  EXPECT_GE(unfolded, 0.68);
  EXPECT_LE(unfolded, 0.78);
  for (const ProtocolPoint& p : points)
    if (p.state.lambda_x > unfolded + 0.03) {
      EXPECT_NEAR(p.state.energy / p.state.energy_ref, 1.0, 1e-4) << p.state.lambda_x;
    }
}

// Fig. 1: Y junctions at strong compression turn into I's on unloading.
// A 48 x 48 x 9 layer (h = 8 a) relaxed for 12000 steps at 0.54 from noise
// 0.05 a has at least as many Y's as I's (seed 1: 6 Y, 1 I; seed 2: 3 and
// 3), and none is left at 0.64 and 0.66, where only I's (6 to 8) remain.
TEST(PaperBounds, YJunctionsAtStrongCompressionBecomeIsOnUnloading) {
  const std::vector<ProtocolPoint> points = unload_from_054(48, 48, 9, 0.05, 12000, 0.66);
  ASSERT_EQ(points.size(), 7u);
  const ProtocolPoint& first = points.front();
  EXPECT_GE(first.state.sulci.Y, 3)
      << "I " << first.state.sulci.I << " networks " << first.state.sulci.networks;
  EXPECT_GE(first.state.sulci.Y, first.state.sulci.I);
  for (const ProtocolPoint& p : points)
    if (p.state.lambda_x > 0.63) {
      EXPECT_EQ(p.state.sulci.Y, 0) << p.state.lambda_x;
      EXPECT_EQ(p.state.sulci.networks, 0) << p.state.lambda_x;
      EXPECT_GT(p.state.sulci.I, 3) << p.state.lambda_x;
    }
}

// Fig. 4: with eps_y / eps_x = 0 (lambda_y = 1) the sulci are straight
// stripes perpendicular to x: the height varies along x only.
TEST(PaperBounds, PlaneStrainSulciRunPerpendicularToX) {
  Scenario s = testing::small_layer(24, 24, 7, 0.4, 0.1);
  s.load.lambda_y = 1.0;
  s.dynamics.kernel = ForceKernel::kFast;
  Simulation sim(s);
  sim.advance(14000);
  const Diagnostics d = measure_state(sim);
  EXPECT_GT(d.contacts, 0);
  EXPECT_LT(d.energy / d.energy_ref, 0.995);
  EXPECT_GE(d.sulci.I, 1);
  EXPECT_EQ(d.sulci.Y, 0);
  EXPECT_EQ(d.sulci.networks, 0);
  EXPECT_GT(surface_anisotropy(sim), 0.9);
}

}  // namespace
}  // namespace sulci
