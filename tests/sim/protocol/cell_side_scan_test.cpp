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
  // Samples far from a parabola: the fit would put its vertex 0.2 below the
  // lowest point, 5e7 times the nearer rise; the lowest point stands.
  EXPECT_EQ(parabola_vertex(0.5, 1.98, 1.0, 1.0000000121, 1.7, 1.0000000164, &ymin), 1.0);
  EXPECT_EQ(ymin, 1.0000000121);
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

// --fixed-spacing: the node counts follow the side, rounded to counts the
// mesh closes periodically, so the in-plane spacing stays the base's.
TEST(SideScan, FixedSpacingGrowsTheNodeCountsWithTheSide) {
  Scenario s = testing::small_layer(8, 8, 5, 0.8, 0.0);  // h = 4 a, box 2 h x 2 h
  EXPECT_EQ(counts_at_spacing(s, 3.0, 3.0), (std::pair<std::int64_t, std::int64_t>{12, 12}));
  EXPECT_EQ(counts_at_spacing(s, 2.6, 2.0), (std::pair<std::int64_t, std::int64_t>{10, 8}))
      << "10.4 nodes round to the nearest even count";
  s.mesh.side_x = 2.0;  // the same box given by its sides
  s.mesh.side_y = 3.0;
  EXPECT_EQ(counts_at_spacing(s, 2.0, 4.5), (std::pair<std::int64_t, std::int64_t>{8, 12}));
  Scenario hex = s;
  hex.mesh.kind = MeshKind::kHex;
  hex.mesh.nx = 9;
  hex.mesh.ny = 10;
  hex.mesh.side_x = hex.mesh.side_y = 0.0;  // 9 a by 10 rows of sqrt(3)/2 a
  const auto [hx, hy] = counts_at_spacing(hex, 4.0, 4.0);
  EXPECT_EQ(hx, 15) << "16 columns round to a multiple of 3";
  EXPECT_EQ(hy, 18) << "18.48 rows round to an even count";

  s = testing::small_layer(8, 8, 5, 0.8, 0.0);
  s.protocol.kind = ProtocolKind::kRelax;
  s.protocol.max_steps = 2;
  s.protocol.tolerance = 1e-14;
  const SideScanResult r = run_side_scan(s, {2.0, 3.0}, {}, ScanSpacing::kFixed);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.points[0].nx, 8);
  EXPECT_EQ(r.points[1].nx, 12);
  EXPECT_EQ(r.points[1].ny, 12);
  const SideScanResult kept = run_side_scan(s, {2.0, 3.0});
  EXPECT_EQ(kept.points[1].nx, 8) << "by default the node counts stay";

  // Every side is checked before any runs, and a refusal names the side.
  int ran = 0;
  try {
    run_side_scan(
        s, {2.0, 1e6}, [&](const SideScanPoint&) { ++ran; }, ScanSpacing::kFixed);
    ADD_FAILURE() << "a 4 000 000-node side was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("scan side 1000000 h: mesh.nx = 4000000 is invalid"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ran, 0);
}

}  // namespace
}  // namespace sulci
