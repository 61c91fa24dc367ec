// Figures measured on a mirror of a copied state are the original's, bit
// for bit: after the parameters change, and with a mold pressed at another
// stretch than the layer now has.
#include "sim/analysis/state_mirror.h"

#include <gtest/gtest.h>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/analysis/surface_snapshot_builder.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

void expect_same_figures(Simulation& live, StateMirror& mirror) {
  const StateFigures copy = mirror.measure(copy_state(live));
  const Diagnostics d = measure_state(live);
  const SurfaceSnapshot s = make_surface_snapshot(live, d);
  const Diagnostics& m = copy.diagnostics;
  EXPECT_EQ(m.step, d.step);
  EXPECT_EQ(m.lambda_x, d.lambda_x);
  EXPECT_EQ(m.energy, d.energy);
  EXPECT_EQ(m.energy_ref, d.energy_ref);
  EXPECT_EQ(m.kinetic, d.kinetic);
  EXPECT_EQ(m.residual, d.residual);
  EXPECT_EQ(m.contacts, d.contacts);
  EXPECT_EQ(m.contact_energy, d.contact_energy);
  EXPECT_EQ(m.mold_energy, d.mold_energy);
  EXPECT_EQ(m.dt, d.dt);
  EXPECT_EQ(m.sulci.I, d.sulci.I);
  EXPECT_EQ(m.sulci.Y, d.sulci.Y);
  EXPECT_EQ(m.sulci.networks, d.sulci.networks);
  EXPECT_EQ(copy.surface.position, s.position);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(copy.surface.field[f], s.field[f]) << "field " << f;
  EXPECT_EQ(copy.surface.sides.field[0], s.sides.field[0]);
  EXPECT_EQ(copy.surface.energy_ratio, s.energy_ratio);
}

TEST(StateMirror, FiguresOfTheCopyAreTheOriginals) {
  Scenario s = testing::small_layer(16, 16, 5, 0.5, 0.05);
  s.mold.pattern = MoldPattern::kSquare;
  Simulation live(s);
  StateMirror mirror;
  live.advance(300);
  {
    SCOPED_TRACE("rough, compressed");
    expect_same_figures(live, mirror);
  }
  // The same run later, and after a jump back to the flat layer: the mirror
  // keeps its contact lists and updates them from the new positions.
  live.advance(200);
  {
    SCOPED_TRACE("200 steps later");
    expect_same_figures(live, mirror);
  }
  live.reset_homogeneous(false);
  {
    SCOPED_TRACE("back to the flat layer");
    expect_same_figures(live, mirror);
  }
  live.advance(100);
  // New material and stretch: the mirror takes the parameters.
  MaterialSpec stiffer = s.material;
  stiffer.K = 20.0;
  live.set_material(stiffer);
  live.set_stretch(0.52, 0.52);
  live.advance(20);
  {
    SCOPED_TRACE("new parameters");
    expect_same_figures(live, mirror);
  }
  // A mold pressed at 0.52, then the layer stretched to 0.55 under it.
  live.press_mold();
  live.set_mold_depth(0.5);
  live.set_stretch(0.55, 0.55);
  live.advance(10);
  {
    SCOPED_TRACE("mold pressed at another stretch");
    expect_same_figures(live, mirror);
    EXPECT_GT(measure_state(live).mold_energy, 0.0);
  }
  // A new mesh: the mirror starts again.
  Simulation other(testing::small_layer(12, 10, 4, 0.6, 0.05));
  other.advance(30);
  SCOPED_TRACE("another mesh");
  expect_same_figures(other, mirror);
}

}  // namespace
}  // namespace sulci
