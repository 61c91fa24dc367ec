// Each window preset does what its "what to watch for" line promises, on the
// window's own layer: its scenario (the paper's file with the window's
// overrides) is run the way the window runs it (a fresh layer, then the
// protocol from there), headless, and the sulcus counts are checked where
// the line names them. Step counts, not seconds, bound each run; the seconds
// on this machine are printed beside the counts.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "app/gui/paper_presets.h"
#include "sim/analysis/sulcus_analysis.h"
#include "sim/dynamics/simulation.h"
#include "sim/protocol/protocol_runner.h"

namespace sulci {
namespace {

const Preset& preset_named(const std::string& prefix) {
  static const std::vector<Preset> presets = [] {
    std::string error;
    auto p = teaching_presets(interactive_scenario(), &error);
    EXPECT_TRUE(error.empty()) << error;
    return p;
  }();
  for (const Preset& p : presets)
    if (p.name.rfind(prefix, 0) == 0) return p;
  ADD_FAILURE() << "no preset named " << prefix;
  return presets.front();
}

// What a run of a preset leaves: the stage ends of its protocol, or the
// counts every `every` steps of a plain run.
struct Outcome {
  std::vector<ProtocolPoint> stages;
  std::vector<Diagnostics> samples;
  double seconds = 0;
};

Outcome run_preset(const Preset& p, std::int64_t max_steps, std::int64_t every = 250) {
  omp_set_num_threads(2);
  const auto start = std::chrono::steady_clock::now();
  Outcome out;
  Simulation sim(p.scenario);
  const bool staged = p.scenario.protocol.kind != ProtocolKind::kSteps;
  std::unique_ptr<ProtocolRunner> protocol;
  if (staged) protocol = std::make_unique<ProtocolRunner>(sim, ProtocolRunner::Start::kNow);
  while (sim.step_count() < max_steps && !(protocol && protocol->done(sim))) {
    const double residual = sim.advance(1);
    if (protocol) protocol->after_step(sim, residual);
    // A rollback passes a step again: sample it once.
    const bool sampled = !out.samples.empty() && out.samples.back().step >= sim.step_count();
    if (!staged && !sampled && sim.step_count() % every == 0)
      out.samples.push_back(measure_state(sim));
  }
  if (protocol) out.stages = protocol->points();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %lld steps in %.1f s\n", p.name.c_str(),
              static_cast<long long>(sim.step_count()), out.seconds);
  for (const ProtocolPoint& s : out.stages)
    std::printf("  %-7s lambda_x %.3f lambda_y %.3f after %5lld steps: %2d I %2d Y %d networks\n",
                s.phase.c_str(), s.state.lambda_x, s.state.lambda_y,
                static_cast<long long>(s.steps), s.state.sulci.I, s.state.sulci.Y,
                s.state.sulci.networks);
  for (const Diagnostics& d : out.samples)
    std::printf("  step %5lld: %2d I %2d Y %d networks %d junctions, U/U_ref %.4f\n",
                static_cast<long long>(d.step), d.sulci.I, d.sulci.Y, d.sulci.networks,
                d.sulci.junctions, d.energy / d.energy_ref);
  return out;
}

int sulci(const Diagnostics& d) {
  return d.sulci.I + d.sulci.Y + d.sulci.networks;
}

// The quick start: mostly Y's at 0.54 within the first 3000 steps (about
// 10 s in the window on this machine), and still more Y's than I's at 4000.
TEST(PresetOutcomes, QuickStartGrowsMostlyYsAt054) {
  const Outcome o = run_preset(preset_named("Sulcify"), 4000);
  ASSERT_FALSE(o.samples.empty());
  int first_sulci = -1;
  for (const Diagnostics& d : o.samples)
    if (first_sulci < 0 && sulci(d) > 0) first_sulci = int(d.step);
  EXPECT_GT(first_sulci, 0);
  EXPECT_LE(first_sulci, 2000);
  const Diagnostics& end = o.samples.back();
  EXPECT_GT(end.sulci.Y, end.sulci.I) << "at step " << end.step;
}

// Fig. 1: Y's at 0.54 that turn into I's as lambda rises, then unfold.
TEST(PresetOutcomes, Fig1UnloadingTurnsYsIntoIsThenUnfolds) {
  const Outcome o = run_preset(preset_named("Fig. 1"), 40000);
  ASSERT_GE(o.stages.size(), 10u);
  const Diagnostics& first = o.stages.front().state;
  EXPECT_NEAR(first.lambda_x, 0.54, 1e-9);
  EXPECT_GT(first.sulci.Y, first.sulci.I) << "mostly Y's at 0.54";
  // Where the last Y is gone, I's remain; and every sulcus unfolds before 0.78.
  double last_y = 0, last_sulcus = 0;
  int i_when_ys_gone = -1;
  for (const ProtocolPoint& p : o.stages) {
    if (p.state.sulci.Y > 0) last_y = p.state.lambda_x;
    if (sulci(p.state) > 0) last_sulcus = p.state.lambda_x;
  }
  for (const ProtocolPoint& p : o.stages)
    if (p.state.lambda_x > last_y + 1e-9 && i_when_ys_gone < 0) i_when_ys_gone = p.state.sulci.I;
  EXPECT_GT(i_when_ys_gone, 0) << "the Y's turn into I's, not straight into a flat layer";
  EXPECT_LT(last_y, last_sulcus) << "I's outlive the Y's";
  EXPECT_GT(last_y, 0.60) << "Y's and I's coexist past 0.6";
  EXPECT_LT(last_y, 0.71) << "the Y's are gone near the Biot point";
  EXPECT_GT(last_sulcus, 0.66);
  EXPECT_EQ(sulci(o.stages.back().state), 0) << "unfolded by the ramp's end";
}

// Fig. 2a: the square mold's I's stay after release at 0.62.
TEST(PresetOutcomes, Fig2aSquareMoldIsStayAfterRelease) {
  const Outcome o = run_preset(preset_named("Fig. 2a"), 20000);
  ASSERT_GE(o.stages.size(), 2u);
  const Diagnostics& pressed = o.stages[o.stages.size() - 2].state;
  const Diagnostics& released = o.stages.back().state;
  EXPECT_EQ(o.stages.back().phase, "release");
  EXPECT_GE(released.sulci.I, 2);
  EXPECT_EQ(released.sulci.Y, 0);
  EXPECT_EQ(released.sulci.I, pressed.sulci.I) << "they stay";
}

// Fig. 2b: the hexagonal mold's Y's keep their triple junctions after release at 0.54.
TEST(PresetOutcomes, Fig2bHexMoldYsKeepTheirJunctions) {
  const Outcome o = run_preset(preset_named("Fig. 2b"), 20000);
  ASSERT_GE(o.stages.size(), 2u);
  const Diagnostics& released = o.stages.back().state;
  EXPECT_EQ(o.stages.back().phase, "release");
  EXPECT_GE(released.sulci.junctions, 2);
  EXPECT_EQ(released.sulci.I, 0);
}

// The last stage of a ramp with a sulcus, as the paper's measure lambda_x sqrt(lambda_y).
double last_sulcified_measure(const Outcome& o) {
  double last = 0;
  for (const ProtocolPoint& p : o.stages)
    if (sulci(p.state) > 0) last = p.measure();
  return last;
}

// Fig. 4, plane strain: straight stripes (I's, no junction) that unfold one
// by one, near 0.52 on the window's layer (h = 8 a, 600-step stages under
// gamma 0.1; the paper's relaxed 0.62 is not reached there).
TEST(PresetOutcomes, Fig4PlaneStrainStripesUnfoldOneByOne) {
  const Outcome o = run_preset(preset_named("Fig. 4: eps_y/eps_x = 0 "), 60000);
  ASSERT_FALSE(o.stages.empty());
  const Diagnostics& first = o.stages.front().state;
  EXPECT_GE(first.sulci.I, 2);
  EXPECT_EQ(first.sulci.Y + first.sulci.networks, 0);
  const double unfold = last_sulcified_measure(o);
  EXPECT_GT(unfold, 0.48);
  EXPECT_LT(unfold, 0.58);
  // One by one: some stage between the first and the flat one has fewer.
  int between = 0;
  for (const ProtocolPoint& p : o.stages)
    between += p.state.sulci.I > 0 && p.state.sulci.I < first.sulci.I;
  EXPECT_GE(between, 2);
}

// Fig. 4, eps_y/eps_x = 0.5: stripes, some of them broken.
TEST(PresetOutcomes, Fig4HalfRatioStripes) {
  const Outcome o = run_preset(preset_named("Fig. 4: eps_y/eps_x = 0.5"), 60000);
  ASSERT_FALSE(o.stages.empty());
  EXPECT_GE(o.stages.front().state.sulci.I, 2);
}

// Fig. 4, eps_y/eps_x = 0.85: Y's appear at the start; I's on unloading.
TEST(PresetOutcomes, Fig4NearlyIsotropicGrowsYs) {
  const Outcome o = run_preset(preset_named("Fig. 4: eps_y/eps_x = 0.85"), 60000);
  ASSERT_FALSE(o.stages.empty());
  EXPECT_GE(o.stages.front().state.sulci.Y, 1);
  int later_i = 0;
  for (const ProtocolPoint& p : o.stages) later_i = std::max(later_i, p.state.sulci.I);
  EXPECT_GE(later_i, 1);
}

// The supplement's cycle: flat while loading, sulci at the turn that persist
// on unloading where the loading was flat (hysteresis).
TEST(PresetOutcomes, CycleShowsHysteresis) {
  const Outcome o = run_preset(preset_named("Supplement"), 100000);
  ASSERT_GE(o.stages.size(), 4u);
  int hysteretic = 0;
  for (const ProtocolPoint& up : o.stages) {
    if (up.phase != "unload" || sulci(up.state) == 0) continue;
    for (const ProtocolPoint& down : o.stages)
      if (down.phase == "load" && std::abs(down.state.lambda_x - up.state.lambda_x) < 1e-6 &&
          sulci(down.state) == 0)
        ++hysteretic;
  }
  EXPECT_GE(hysteretic, 2) << "stretches where unloading keeps sulci that loading did not have";
  // Flat while loading past the Biot point (lambda 0.666).
  for (const ProtocolPoint& down : o.stages) {
    if (down.phase == "load" && down.state.lambda_x > 0.62) {
      EXPECT_EQ(sulci(down.state), 0) << "at lambda " << down.state.lambda_x;
    }
  }
}

// Fig. 5a: a compressible layer (K = 2 mu) forms a connected network.
TEST(PresetOutcomes, Fig5aCompressibleLayerFormsANetwork) {
  const Preset& p = preset_named("Fig. 5a");
  EXPECT_EQ(p.scenario.material.K, 2.0);
  const Outcome o = run_preset(p, 2500);
  int networked = 0;
  for (const Diagnostics& d : o.samples) networked += d.sulci.networks > 0;
  EXPECT_GT(networked, 0) << "a network within 2500 steps";
  // A network of junctions, not isolated I's.
  const Diagnostics& end = o.samples.back();
  EXPECT_EQ(end.sulci.I, 0);
  EXPECT_GE(end.sulci.junctions, 6);
}

}  // namespace
}  // namespace sulci
