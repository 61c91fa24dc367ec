// The run driver: what one step reports (stage ends, rollbacks, a stopped
// run, the protocol's end) against what the protocol and the simulation
// hold, and its re-basing onto another simulation.
#include "sim/protocol/run_driver.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

Scenario short_ramp() {
  Scenario s = testing::small_layer(8, 8, 4, 0.8, 0.0);
  s.protocol.kind = ProtocolKind::kRamp;
  s.protocol.target = 0.74;
  s.protocol.increment = 0.02;
  s.protocol.strain_ratio = 1.0;
  s.protocol.tolerance = 1e-4;
  s.protocol.max_steps = 200;
  s.run.steps = 1000000;
  return s;
}

// The stage-ended events of a ramp are its protocol points, one per stage in
// order, on the steps and with the energies of a hand-written loop; the
// finished event comes once, with the last stage's end.
TEST(RunDriver, StageEventsAreTheProtocolPointsAndFinishedComesOnce) {
  Simulation reference(short_ramp());
  ProtocolRunner hand(reference);
  while (!hand.done(reference)) hand.after_step(reference, reference.advance(1));

  Simulation sim(short_ramp());
  RunDriver driver(sim, std::make_unique<ProtocolRunner>(sim));
  std::vector<ProtocolPoint> ended;
  int finished = 0;
  std::int64_t finished_at = -1;
  for (int k = 0; k < 5000 && !driver.protocol_done(); ++k) {
    const StepEvents e = driver.step();
    EXPECT_TRUE(e.stepped);
    EXPECT_FALSE(e.rolled_back);
    if (e.stage_ended) ended.push_back(*e.stage_ended);
    if (e.finished) {
      ++finished;
      finished_at = sim.step_count();
    }
  }
  // Steps after the end report no second finish.
  for (int k = 0; k < 20; ++k) finished += driver.step().finished ? 1 : 0;

  ASSERT_EQ(ended.size(), 4u);  // 0.80, 0.78, 0.76, 0.74
  ASSERT_EQ(hand.points().size(), 4u);
  const std::vector<ProtocolPoint>& points = driver.protocol()->points();
  ASSERT_EQ(points.size(), 4u);
  for (std::size_t i = 0; i < ended.size(); ++i) {
    EXPECT_EQ(ended[i].stage, std::int64_t(i));
    EXPECT_NEAR(ended[i].state.lambda_x, 0.8 - 0.02 * double(i), 1e-12);
    EXPECT_EQ(ended[i].state.step, points[i].state.step);
    EXPECT_EQ(ended[i].steps, points[i].steps);
    EXPECT_EQ(ended[i].state.step, hand.points()[i].state.step);
    EXPECT_EQ(ended[i].state.energy, hand.points()[i].state.energy);
    EXPECT_EQ(ended[i].relaxed, hand.points()[i].relaxed);
  }
  EXPECT_EQ(finished, 1);
  EXPECT_EQ(finished_at, ended.back().state.step);
}

// A time step far past stability rolls back: each fault is reported once,
// by the step that hit it, which says the state went back to its target.
TEST(RunDriver, AForcedFaultGivesARollbackEventReportedOnce) {
  Scenario s = testing::small_layer(16, 16, 5, 0.6, 0.05);
  s.dynamics.dt_factor = 10.0;  // about 3x past the explicit scheme's stability limit
  Simulation sim(s);
  RunDriver driver(sim);  // no protocol: live stepping
  std::size_t reported = 0;
  int rollbacks = 0;
  for (int k = 0; k < 400; ++k) {
    const StepEvents e = driver.step();
    ASSERT_FALSE(e.stopped) << e.stop_message;
    EXPECT_FALSE(e.stage_ended);
    EXPECT_FALSE(e.finished);
    EXPECT_EQ(e.rolled_back, !e.faults.empty());
    if (e.rolled_back) {
      ++rollbacks;
      EXPECT_EQ(sim.step_count(), e.faults.back().rolled_back_to);
      EXPECT_LT(e.faults.back().rolled_back_to, e.faults.back().step);
      EXPECT_EQ(e.faults.back().reason, sim.faults()[reported + e.faults.size() - 1].reason);
    }
    reported += e.faults.size();
  }
  EXPECT_GE(rollbacks, 1);
  EXPECT_EQ(reported, sim.faults().size());
  EXPECT_LE(sim.state().dt_scale, 0.5);
}

// A node pushed through the layer cannot be recovered from: six rollbacks,
// then a stop with its message, the last good state in place, no finish.
TEST(RunDriver, RepeatedFaultsStopTheRunWithItsMessage) {
  Simulation sim(testing::small_layer(8, 8, 4, 0.8, 0.0));
  DynamicState st = sim.state();
  const int n = sim.mesh().node_index(3, 3, 3);
  st.x[3 * n + 2] -= 3.0;
  sim.restore(st);
  Scenario relax = sim.scenario();
  relax.protocol.kind = ProtocolKind::kRelax;
  relax.protocol.tolerance = 1e-9;
  relax.protocol.max_steps = 100000;
  sim.update_parameters(relax);
  RunDriver driver(sim, std::make_unique<ProtocolRunner>(sim, ProtocolRunner::Start::kNow));
  std::size_t reported = 0;
  StepEvents last;
  for (int k = 0; k < 2000; ++k) {
    last = driver.step();
    reported += last.faults.size();
    EXPECT_FALSE(last.stage_ended);
    if (last.stopped) break;
  }
  ASSERT_TRUE(last.stopped);
  EXPECT_FALSE(last.stepped);
  EXPECT_TRUE(last.rolled_back);
  EXPECT_FALSE(last.finished);
  EXPECT_FALSE(last.stop_message.empty());
  EXPECT_EQ(reported, 6u);  // 1/2 ... 1/64, each once
  EXPECT_EQ(sim.step_count(), sim.last_good().step);
}

// Re-based onto another simulation (a reset, a loaded checkpoint), the
// driver drops the old protocol and reports only that simulation's new faults.
TEST(RunDriver, RebasedItDropsTheProtocolAndCountsTheNewSimulationsFaults) {
  Simulation first(short_ramp());
  RunDriver driver(first, std::make_unique<ProtocolRunner>(first));
  driver.step();
  ASSERT_NE(driver.protocol(), nullptr);

  Scenario s = testing::small_layer(16, 16, 5, 0.6, 0.05);
  s.dynamics.dt_factor = 10.0;
  Simulation second(s);
  while (second.faults().empty()) second.advance(1);
  const std::size_t before = second.faults().size();
  driver.rebase(second);
  EXPECT_EQ(driver.protocol(), nullptr);
  EXPECT_FALSE(driver.protocol_done());
  std::size_t reported = 0;
  for (int k = 0; k < 300; ++k) reported += driver.step().faults.size();
  EXPECT_EQ(reported, second.faults().size() - before);
  EXPECT_EQ(first.step_count(), 1);  // the old simulation is left alone
}

}  // namespace
}  // namespace sulci
