#include "sim/dynamics/newton_minimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/contact/surface_intersections.h"
#include "sim/dynamics/simulation.h"
#include "sim/protocol/protocol_runner.h"
#include "tests/sim/test_scenarios.h"
#include "tests/sim/thread_runs.h"

namespace sulci {
namespace {

// The FIRE relaxation test's start: a homogeneous layer stretched 10 % too tall.
void stretch_heights(Simulation& sim, double factor) {
  DynamicState st = sim.state();
  for (std::size_t n = 2; n < st.x.size(); n += 3) st.x[n] *= factor;
  sim.restore(st);
}

// Newton iterations until the residual is below tol; the residuals in order.
std::vector<double> newton_residuals(Simulation& sim, double tol, int cap) {
  std::vector<double> r;
  for (int i = 0; i < cap; ++i) {
    r.push_back(sim.advance(1));
    if (r.back() <= tol) break;
  }
  return r;
}

Scenario with_newton(Scenario s) {
  s.dynamics.integrator = Integrator::kNewton;
  return s;
}

TEST(Newton, ConvergesQuadraticallyNearTheMinimumOfAPerturbedHomogeneousLayer) {
  // 16 x 16 x 9 has more free nodes than the coarsest multigrid level holds:
  // the preconditioner's coarse levels are exercised.
  Simulation sim(with_newton(testing::small_layer(16, 16, 9, 0.8, 0.2)));
  stretch_heights(sim, 1.1);
  const std::vector<double> r = newton_residuals(sim, 1e-11, 20);
  ASSERT_LE(r.back(), 1e-11) << "after " << r.size() << " iterations";
  EXPECT_LE(r.size(), 10u);
  int measured = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    // Between 1e-2 and the rounding floor, r_{k+1} / r_k^2 stays bounded.
    if (!(r[k] < 1e-2 && r[k + 1] > 1e-10)) continue;
    worst = std::max(worst, r[k + 1] / (r[k] * r[k]));
    ++measured;
  }
  EXPECT_GE(measured, 2);
  EXPECT_LT(worst, 20.0) << "residuals do not fall quadratically";
  // A homogeneous minimum is the homogeneous state: U = U_ref.
  const Diagnostics d = sim.diagnostics();
  EXPECT_NEAR(d.energy / d.energy_ref, 1.0, 1e-12);
  NewtonMinimizer probe(sim.mesh());
  EXPECT_GE(probe.levels(), 2);
}

TEST(Newton, ReachesTheRelaxedEnergyOfFire) {
  Scenario s = testing::small_layer(8, 8, 5, 0.8, 0.2);
  s.dynamics.kernel = ForceKernel::kReference;
  s.dynamics.integrator = Integrator::kFire;
  Simulation fire(s);
  stretch_heights(fire, 1.1);
  double residual = 1.0;
  while (residual > 1e-7 && fire.step_count() < 40000) residual = fire.advance(1);
  ASSERT_LE(residual, 1e-7);
  Simulation newton(with_newton(s));
  stretch_heights(newton, 1.1);
  const std::vector<double> r = newton_residuals(newton, 1e-10, 30);
  ASSERT_LE(r.back(), 1e-10);
  const double ef = fire.diagnostics().energy, en = newton.diagnostics().energy;
  EXPECT_NEAR(en / ef, 1.0, 1e-8);
  EXPECT_LT(newton.step_count() * 20, fire.step_count());
}

TEST(Newton, RelaxesASulcifiedLayerToTightToleranceWithoutInversionOrIntersection) {
  // Grown from noise by the damped dynamics, then handed to Newton.
  Simulation sim(testing::small_layer(24, 24, 7, 0.54, 1e-3));
  while (sim.step_count() < 6000) sim.advance(6000 - sim.step_count());
  const Diagnostics grown = sim.diagnostics();
  ASSERT_GT(grown.contacts, 50) << "the layer must have sulcified";
  DynamicsSpec dyn = sim.scenario().dynamics;
  dyn.integrator = Integrator::kNewton;
  sim.set_dynamics(dyn);
  const std::vector<double> r = newton_residuals(sim, 1e-8, 300);
  EXPECT_LE(r.back(), 1e-8) << "after " << r.size() << " iterations";
  // 97 iterations measured (2026-12-17); 157 with the entering pairs in the model.
  EXPECT_LE(r.size(), 120u);
  const Diagnostics d = sim.diagnostics();
  EXPECT_LE(d.residual, 1e-8);
  EXPECT_EQ(d.inverted, 0);
  EXPECT_EQ(count_surface_intersections(sim.mesh(), sim.state().x.data()), 0);
  EXPECT_GT(d.contacts, 50);
  // The damped state was not at a minimum: relaxing lowers the energy.
  EXPECT_LT(d.energy, grown.energy);
  EXPECT_EQ(sim.faults().size(), 0u);
}

TEST(Newton, OneAndTwoThreadsGiveTheSameBitsAndAnInterruptedRunResumesExactly) {
  const Scenario s = with_newton(testing::small_layer(16, 12, 5, 0.6, 0.3));
  const DynamicState a = testing::run_with_threads(s, 1, 12).state,
                     b = testing::run_with_threads(s, 2, 12).state;
  EXPECT_EQ(a.x, b.x);
  Simulation straight(s), first(s);
  straight.advance(12);
  first.advance(5);
  Simulation resumed(s);
  resumed.restore(first.state());
  resumed.advance(7);
  EXPECT_EQ(resumed.state().x, straight.state().x);
  EXPECT_EQ(resumed.state().step, 12);
}

TEST(Newton, ProtocolStagesEndRelaxedInDoublePrecisionAndStartFromThePrediction) {
  // A homogeneous layer ramped by Newton stages: each stage's start is the
  // previous state carried to the new stretch, exact for a homogeneous
  // layer, so every stage ends relaxed within one or two iterations.
  Scenario s = with_newton(testing::small_layer(8, 8, 5, 0.8, 0.0));
  s.protocol.kind = ProtocolKind::kRamp;
  s.protocol.target = 0.85;
  s.protocol.increment = 0.01;
  s.protocol.tolerance = 1e-9;
  s.protocol.max_steps = 50;
  s.protocol.hold_steps = 0;
  Simulation sim(s);
  ProtocolRunner runner(sim);
  while (!runner.done(sim)) runner.after_step(sim, sim.advance(1));
  ASSERT_EQ(runner.points().size(), 6u);
  for (const ProtocolPoint& p : runner.points()) {
    EXPECT_TRUE(p.relaxed) << "stage " << p.stage;
    EXPECT_LE(p.state.residual, s.protocol.tolerance) << "stage " << p.stage;
    EXPECT_LE(p.steps, 2) << "stage " << p.stage;
    EXPECT_NEAR(p.state.energy / p.state.energy_ref, 1.0, 1e-12);
  }
}

TEST(Newton, PredictedStretchOfAHomogeneousLayerIsTheNewHomogeneousState) {
  Simulation sim(testing::small_layer(8, 8, 5, 0.7, 0.0));
  sim.set_stretch_predicted(0.75, 0.72);
  EXPECT_LT(sim.diagnostics().residual, 1e-10);
  Simulation fresh(testing::small_layer(8, 8, 5, 0.75, 0.0));
  fresh.set_stretch(0.75, 0.72);
  fresh.reset_homogeneous(false);
  for (std::size_t i = 0; i < sim.state().x.size(); ++i)
    EXPECT_NEAR(sim.state().x[i], fresh.state().x[i], 1e-12);
}

TEST(Newton, NegativeCurvatureDirectionSpeedsTheDescentFromASaddle) {
  // A flat layer compressed past the Biot point (lambda 0.5 against about
  // 0.67) is a saddle: the exact Hessian is indefinite, so CG meets
  // negative curvature. Its direction, added downhill to the truncated
  // step, must lower the energy further in the same iterations (measured:
  // 22.9 against 0.063 mu a^3 in six iterations).
  const Scenario s = with_newton(testing::small_layer(16, 16, 9, 0.5, 1e-2));
  Simulation sim(s);
  const EnergyTerms terms{&sim.mesh(), &sim.grown_shapes(), sim.material(), nullptr, nullptr};
  double energy[2] = {0.0, 0.0};
  int truncated[2] = {0, 0};
  for (int with = 0; with < 2; ++with) {
    NewtonMinimizer newton(sim.mesh());
    newton.set_negative_curvature_scale(with ? NewtonMinimizer::kNegativeCurvatureScale : 0.0);
    std::vector<double> x = sim.state().x;
    for (int i = 0; i < 6; ++i) {
      const NewtonReport r = newton.iterate(terms, x);
      truncated[with] += r.truncated;
      energy[with] = r.energy;
    }
  }
  ASSERT_GE(truncated[0], 3) << "the saddle gave CG no negative curvature";
  EXPECT_GE(truncated[1], 1);
  const double drop0 = sim.diagnostics().energy - energy[0];
  const double drop1 = sim.diagnostics().energy - energy[1];
  EXPECT_GT(drop0, 0.0);
  EXPECT_GT(drop1, 10.0 * drop0) << "with the direction " << drop1 << ", without " << drop0;
}

}  // namespace
}  // namespace sulci
