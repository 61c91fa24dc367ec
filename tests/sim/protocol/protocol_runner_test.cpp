// The protocols: the stages they expand into, what a run of them produces,
// and that a checkpoint taken mid-protocol resumes exactly.
#include "sim/protocol/protocol_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "sim/dynamics/simulation.h"
#include "sim/io/checkpoint.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

Scenario ramp_scenario(double from, double to, double increment, double ratio) {
  Scenario s = testing::small_layer(8, 8, 4, from, 0.0);
  s.protocol.kind = ProtocolKind::kRamp;
  s.protocol.target = to;
  s.protocol.increment = increment;
  s.protocol.strain_ratio = ratio;
  s.protocol.tolerance = 1e-6;
  s.protocol.max_steps = 5000;
  s.run.steps = 1000000;
  return s;
}

std::vector<ProtocolPoint> run_to_end(Simulation& sim, ProtocolRunner& p) {
  while (!p.done(sim)) p.after_step(sim, sim.advance(1));
  return p.points();
}

// A fresh run at another stretch than its first stage's starts from that
// stage's homogeneous state; one given positions (sulci run --from) keeps
// them and only takes the stage's stretch, and its state then resumes with
// nothing reset.
TEST(ProtocolRunner, GivenPositionsAreKeptWhereAFreshRunIsReset) {
  Scenario s = testing::small_layer(8, 8, 4, 0.6, 0.05);
  Simulation source(s);
  source.advance(50);
  const std::vector<double> kept = source.state().x;
  s.load.lambda_x = s.load.lambda_y = 0.7;  // the first stage's stretch
  for (const auto start :
       {ProtocolRunner::Start::kResume, ProtocolRunner::Start::kGivenPositions}) {
    Simulation sim(s);
    DynamicState given = sim.state();
    given.x = kept;
    given.lambda_x = given.lambda_y = 0.6;
    sim.restore(given);
    ProtocolRunner runner(sim, start);
    EXPECT_EQ(sim.state().lambda_x, 0.7);
    EXPECT_EQ(sim.state().lambda_y, 0.7);
    if (start == ProtocolRunner::Start::kResume) {
      EXPECT_NE(sim.state().x, kept) << "a fresh run starts from the homogeneous state";
      continue;
    }
    EXPECT_EQ(sim.state().x, kept);
    // Its step-0 state, restored as resume does, is left as it is.
    Simulation resumed(s);
    resumed.restore(sim.state());
    ProtocolRunner again(resumed);
    EXPECT_EQ(resumed.state().x, kept);
    sim.advance(20);
    resumed.advance(20);
    EXPECT_EQ(sim.state().x, resumed.state().x);
  }
}

TEST(ProtocolStages, RampHasMonotoneLambdaInTheRequestedIncrementsOnTheStrainRatioLine) {
  const auto st = protocol_stages(ramp_scenario(0.6, 0.7, 0.03, 0.5));
  ASSERT_EQ(st.size(), 5u);  // relax at 0.60, then 0.63, 0.66, 0.69 and the target 0.70
  const double expect[] = {0.6, 0.63, 0.66, 0.69, 0.7};
  for (std::size_t i = 0; i < st.size(); ++i) {
    EXPECT_NEAR(st[i].lambda_x, expect[i], 1e-12);
    EXPECT_NEAR(st[i].lambda_y, 1.0 + 0.5 * (st[i].lambda_x - 1.0), 1e-12);
    EXPECT_EQ(st[i].phase, i == 0 ? "relax" : "unload");
    EXPECT_FALSE(st[i].mold);
  }
}

TEST(ProtocolStages, CycleLoadsToTheTurnThenUnloads) {
  Scenario s = ramp_scenario(0.8, 0.8, 0.05, 1.0);
  s.protocol.kind = ProtocolKind::kCycle;
  s.protocol.turn = 0.6;
  const auto st = protocol_stages(s);
  const double expect[] = {0.8, 0.75, 0.7, 0.65, 0.6, 0.65, 0.7, 0.75, 0.8};
  ASSERT_EQ(st.size(), 9u);
  for (std::size_t i = 0; i < st.size(); ++i) {
    EXPECT_NEAR(st[i].lambda_x, expect[i], 1e-12);
    EXPECT_EQ(st[i].phase, i <= 4 ? "load" : "unload") << i;
  }
}

TEST(ProtocolStages, MoldPressesForItsStepsThenReleases) {
  Scenario s = testing::small_layer(8, 8, 4, 0.54, 0.0);
  s.protocol.kind = ProtocolKind::kMold;
  s.mold.pattern = MoldPattern::kHex;
  s.protocol.mold_steps = 77;
  const auto st = protocol_stages(s);
  ASSERT_EQ(st.size(), 2u);
  EXPECT_TRUE(st[0].mold && st[0].fixed);
  EXPECT_EQ(st[0].cap, 77);
  EXPECT_FALSE(st[1].mold);
  EXPECT_EQ(st[1].phase, "release");
}

TEST(ProtocolStages, RampsThatGoNowhereAreRefusedWithTheReason) {
  Scenario s = ramp_scenario(0.7, 0.7, 0.01, 1.0);
  EXPECT_THROW(protocol_stages(s), ScenarioError);
  s.protocol.kind = ProtocolKind::kCycle;
  s.protocol.turn = 0.8;  // above the start: nothing to load
  try {
    protocol_stages(s);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("protocol.turn"), std::string::npos);
  }
}

// The work a ramp may ask for is bounded before any is done: tiny
// increments (even ones that would never advance lambda) are refused.
TEST(ProtocolStages, RampsOfTooManyStagesAreRefusedBeforeAnyIsBuilt) {
  for (const double increment : {1e-6, 1e-9, 1e-300}) {
    const Scenario s = ramp_scenario(0.54, 0.75, increment, 1.0);
    try {
      protocol_stages(s);
      ADD_FAILURE() << increment;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("at most 100000 stages"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(protocol_stages(ramp_scenario(0.54, 0.75, 0.21 / 1000, 1.0)).size(), 1001u);
}

// One definition of relaxed: a stage ends relaxed exactly when the
// double-precision residual it reports is within its tolerance. On the
// default fast pass, a tolerance its force error resolves keeps the stage on
// the fast pass; one it cannot resolve hands the stage to the reference pass.
TEST(ProtocolRunner, RelaxedMeansTheReportedDoubleResidualIsWithinTheTolerance) {
  for (const double tol : {1e-3, 1e-7}) {
    Scenario s = testing::small_layer(8, 8, 5, 0.8, 0.2);
    ASSERT_EQ(s.dynamics.kernel, ForceKernel::kAuto) << "the default is the fast pass";
    s.protocol.kind = ProtocolKind::kRelax;
    s.protocol.tolerance = tol;
    s.protocol.max_steps = 40000;
    s.run.steps = 1000000;
    Simulation sim(s);
    ASSERT_TRUE(sim.uses_fast_kernel());
    ProtocolRunner p(sim);
    bool switched = false;
    while (!p.done(sim)) {
      p.after_step(sim, sim.advance(1));
      switched = switched || sim.state().precise_forces;
    }
    ASSERT_EQ(p.points().size(), 1u);
    const ProtocolPoint& pt = p.points()[0];
    EXPECT_TRUE(pt.relaxed) << tol;
    EXPECT_LE(pt.state.residual, tol);
    EXPECT_LT(pt.steps, 40000);
    EXPECT_EQ(switched, tol < 1e-4) << "tolerance " << tol;
  }
}

TEST(ProtocolRunner, RampRelaxesAFlatLayerAboveTheBiotPointAtEachIncrement) {
  Simulation sim(ramp_scenario(0.8, 0.7, 0.02, 0.5));
  ProtocolRunner p(sim);
  const auto pts = run_to_end(sim, p);
  ASSERT_EQ(pts.size(), 6u);  // 0.80, 0.78, ..., 0.70
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(pts[i].state.lambda_x, 0.8 - 0.02 * double(i), 1e-12);
    EXPECT_NEAR(pts[i].state.lambda_y, 1.0 + 0.5 * (pts[i].state.lambda_x - 1.0), 1e-12);
    EXPECT_NEAR(pts[i].measure(), pts[i].state.lambda_x * std::sqrt(pts[i].state.lambda_y), 1e-15);
    EXPECT_TRUE(pts[i].relaxed);
    EXPECT_LT(pts[i].state.residual, 2e-6);
    EXPECT_NEAR(pts[i].state.energy / pts[i].state.energy_ref, 1.0, 1e-6)
        << "a flat layer stays homogeneous";
    if (i > 0) {
      EXPECT_GT(pts[i].state.step, pts[i - 1].state.step);
    }
  }
  // The CSV row carries the same numbers.
  const std::string row = ProtocolRunner::format_point(pts[2]);
  EXPECT_EQ(row.substr(0, row.find(',')), std::to_string(pts[2].state.step));
  EXPECT_NE(row.find(",load,0.76"), std::string::npos) << row;
}

// The supplement's hysteresis: loaded quasistatically from flat, the layer
// stays smooth past the Biot point; once sulci have formed at the turn,
// unloading keeps them where loading found none, at lower energy, until
// they unfold and both branches are flat again. A 24 x 24 x 7 layer relaxed
// by FIRE. (Close to unfolding this coarse layer's sulci are metastable
// above U_ref, so the comparison stops at lambda = 0.6.)
TEST(HysteresisCycle, UnloadingKeepsSulciBelowTheLoadingBranchUntilTheyUnfold) {
  Scenario s = testing::small_layer(24, 24, 7, 0.8, 2e-2);
  s.dynamics.integrator = Integrator::kFire;
  s.protocol.kind = ProtocolKind::kCycle;
  s.protocol.turn = 0.5;
  s.protocol.target = 0.8;
  s.protocol.increment = 0.03;
  s.protocol.tolerance = 1e-3;
  s.protocol.max_steps = 1000;
  s.protocol.hold_steps = 2500;
  s.run.steps = 1000000;
  Simulation sim(s);
  ProtocolRunner p(sim);
  const auto pts = run_to_end(sim, p);
  std::map<long, ProtocolPoint> load, unload;
  for (const auto& q : pts)
    (q.phase == "load" ? load : unload)[std::lround(q.state.lambda_x * 1000)] = q;
  ASSERT_EQ(load.size(), 11u);
  ASSERT_EQ(unload.size(), 10u);
  EXPECT_GT(load[500].state.contacts, 0) << "sulci at the turn";
  int kept = 0;
  for (const auto& [l, u] : unload) {
    const ProtocolPoint& d = load.at(l);
    if (l <= 600) {
      EXPECT_EQ(d.state.contacts, 0) << "loading stays flat at lambda " << double(l) / 1000.0;
      EXPECT_GT(u.state.contacts, 0)
          << "unloading keeps its sulci at lambda " << double(l) / 1000.0;
      EXPECT_LT(u.state.energy / u.state.energy_ref, d.state.energy / d.state.energy_ref - 0.005)
          << double(l) / 1000.0;
      ++kept;
    }
    if (l >= 710) {
      EXPECT_EQ(u.state.contacts, 0) << "unfolded by lambda " << double(l) / 1000.0;
      EXPECT_NEAR(u.state.energy / u.state.energy_ref, d.state.energy / d.state.energy_ref, 1e-5)
          << double(l) / 1000.0;
    }
  }
  EXPECT_EQ(kept, 3);  // 0.53, 0.56, 0.59
}

TEST(ProtocolRunner, CheckpointTakenMidProtocolResumesBitExactly) {
  Scenario s = ramp_scenario(0.62, 0.56, 0.02, 1.0);
  s.perturbation.amplitude = 0.05;
  s.protocol.max_steps = 60;
  s.protocol.tolerance = 1e-9;  // every stage runs to its cap
  Simulation a(s);
  ProtocolRunner pa(a);
  const auto straight = run_to_end(a, pa);
  ASSERT_EQ(straight.size(), 4u);

  Simulation b(s);
  ProtocolRunner pb(b);
  for (int i = 0; i < 130; ++i) pb.after_step(b, b.advance(1));
  ASSERT_EQ(b.state().protocol_stage, 2);
  const Checkpoint c = decode_checkpoint(encode_checkpoint(b.scenario(), b.state()), "memory");
  EXPECT_EQ(c.state.protocol_stage, 2);
  EXPECT_EQ(c.state.protocol_stage_steps, 10);
  Simulation r(c.scenario);
  r.restore(c.state);
  ProtocolRunner pr(r);
  const auto rest = run_to_end(r, pr);
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(rest.back().state.step, straight.back().state.step);
  EXPECT_EQ(rest.back().state.energy, straight.back().state.energy);
  EXPECT_EQ(
      std::memcmp(r.state().x.data(), a.state().x.data(), a.state().x.size() * sizeof(double)), 0);
}

TEST(ProtocolRunner, MoldIsPressedDuringItsStageAndLiftedAfter) {
  Scenario s = testing::small_layer(16, 16, 5, 0.54, 0.0);
  s.protocol.kind = ProtocolKind::kMold;
  s.mold.pattern = MoldPattern::kSquare;
  s.protocol.mold_steps = 30;
  s.protocol.max_steps = 20;
  Simulation sim(s);
  ProtocolRunner p(sim);
  ASSERT_NE(sim.mold(), nullptr);
  EXPECT_TRUE(sim.state().mold_pressed);
  for (int i = 0; i < 29; ++i) p.after_step(sim, sim.advance(1));
  EXPECT_NE(sim.mold(), nullptr);
  EXPECT_GT(sim.diagnostics().mold_energy, 0.0) << "the ridges press into the surface";
  p.after_step(sim, sim.advance(1));
  EXPECT_EQ(sim.mold(), nullptr);
  EXPECT_FALSE(sim.state().mold_pressed);
  // A checkpoint taken while pressed presses it again on restore.
  Simulation pressed(s);
  ProtocolRunner pp(pressed);
  Simulation restored(s);
  restored.release_mold();
  restored.restore(pressed.state());
  EXPECT_NE(restored.mold(), nullptr);
}

// protocol.release_integrator = "newton": the mold is pressed by the
// scenario's damped dynamics, then the released pattern is relaxed by
// Newton to a tolerance, and a checkpoint taken part way through the
// Newton release resumes with Newton and ends bit-identical.
TEST(ProtocolRunner, MoldReleasedByNewtonRelaxesToTheToleranceAndResumesExactly) {
  Scenario s = testing::small_layer(24, 24, 7, 0.54, 0.0);
  s.protocol.kind = ProtocolKind::kMold;
  s.mold.pattern = MoldPattern::kSquare;
  s.protocol.mold_steps = 400;
  s.protocol.max_steps = 200;
  s.protocol.tolerance = 1e-8;
  s.protocol.release_integrator = StageIntegrator::kNewton;
  s.run.steps = 100000;
  Simulation a(s);
  ProtocolRunner pa(a);
  EXPECT_EQ(a.integrator(), Integrator::kDamped) << "the press is damped";
  while (a.state().protocol_stage < 1) pa.after_step(a, a.advance(1));
  EXPECT_EQ(a.integrator(), Integrator::kNewton) << "the release relaxes by Newton";
  EXPECT_EQ(a.scenario().dynamics.integrator, Integrator::kDamped) << "the scenario keeps its own";
  const auto points = run_to_end(a, pa);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].steps, 400);
  EXPECT_FALSE(points[0].relaxed);
  EXPECT_TRUE(points[1].relaxed);
  EXPECT_LE(points[1].state.residual, 1e-8);
  EXPECT_GT(points[1].state.contacts, 0) << "the released pattern is kept";
  EXPECT_LT(points[1].state.energy / points[1].state.energy_ref, 1.0);
  // The damped dynamics, given as many steps as Newton's cap, does not get there.
  Scenario damped = s;
  damped.protocol.release_integrator = StageIntegrator::kSame;
  Simulation d(damped);
  ProtocolRunner pd(d);
  const auto by_damped = run_to_end(d, pd);
  ASSERT_EQ(by_damped.size(), 2u);
  EXPECT_FALSE(by_damped[1].relaxed);
  EXPECT_GT(by_damped[1].state.residual, 1e3 * points[1].state.residual);

  // Interrupted after 3 Newton iterations of the release, then resumed.
  Simulation b(s);
  ProtocolRunner pb(b);
  while (b.state().protocol_stage < 1 || b.state().protocol_stage_steps < 3)
    pb.after_step(b, b.advance(1));
  const Checkpoint c = decode_checkpoint(encode_checkpoint(b.scenario(), b.state()), "memory");
  EXPECT_EQ(to_json(c.scenario), to_json(s)) << "the checkpoint's scenario is the run's own";
  Simulation r(c.scenario);
  r.restore(c.state);
  ProtocolRunner pr(r);
  EXPECT_EQ(r.integrator(), Integrator::kNewton) << "the stage's own minimiser, again";
  const auto rest = run_to_end(r, pr);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest.back().state.step, points.back().state.step);
  EXPECT_EQ(rest.back().state.energy, points.back().state.energy);
  EXPECT_EQ(
      std::memcmp(r.state().x.data(), a.state().x.data(), a.state().x.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace sulci
