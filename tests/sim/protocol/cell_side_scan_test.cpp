#include "sim/protocol/cell_side_scan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

TEST(SideScan, ParabolaVertexIsExactForAParabola) {
  auto y = [](double x) { return 0.96 + 0.01 * (x - 2.3) * (x - 2.3); };
  double ymin = 0.0;
  EXPECT_NEAR(parabola_vertex(1.5, y(1.5), 2.0, y(2.0), 3.0, y(3.0), &ymin), 2.3, 1e-12);
  EXPECT_NEAR(ymin, 0.96, 1e-12);
  // No minimum between: the middle point stands.
  EXPECT_EQ(parabola_vertex(1, 1, 2, 2, 3, 3, &ymin), 2.0);
}

TEST(SideScan, EachSideRunsOnItsOwnCellWithTheAspectKept) {
  Scenario s = testing::small_layer(8, 8, 4, 0.8, 0.01);
  s.protocol.kind = ProtocolKind::kRelax;
  s.protocol.max_steps = 5;
  s.protocol.tolerance = 1e-14;        // every run goes to its cap
  s.mold.pattern = MoldPattern::kHex;  // aspect sqrt(3) unless side_y is given
  std::vector<double> seen;
  const SideScanResult r =
      run_side_scan(s, {3.0, 2.0, 2.5}, [&](const SideScanPoint& p) { seen.push_back(p.side_x); });
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(seen, (std::vector<double>{2.0, 2.5, 3.0}));  // sorted
  for (const auto& p : r.points) {
    EXPECT_NEAR(p.side_y / p.side_x, std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(p.final.energy / p.final.energy_ref, 1.0, 1e-3)
        << "a nearly flat cell above the Biot point";
    EXPECT_EQ(p.final.step, 5);
  }
  EXPECT_THROW(run_side_scan(s, {}), ScenarioError);
  EXPECT_THROW(run_side_scan(s, {2.0, -1.0}), ScenarioError);
  EXPECT_THROW(run_side_scan(s, {2.0, 2.5, 2.0}), ScenarioError) << "a side named twice";
  // Whatever the energies, the reported optimum is finite and within the scan.
  EXPECT_TRUE(std::isfinite(r.best_side) && std::isfinite(r.best_energy_ratio));
  EXPECT_GE(r.best_side, 2.0);
  EXPECT_LE(r.best_side, 3.0);
}

}  // namespace
}  // namespace sulci
