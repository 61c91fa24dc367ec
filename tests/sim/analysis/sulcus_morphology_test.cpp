#include "sim/analysis/sulcus_morphology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sulci {
namespace {

constexpr int kN = 48;

// A mask with rays drawn from (ci, cj) at the given angles (degrees), `length` cells long.
std::vector<std::uint8_t> rays(double ci, double cj, std::initializer_list<double> angles,
                               double length) {
  std::vector<std::uint8_t> m(kN * kN, 0);
  for (const double a : angles)
    for (double t = 0.0; t <= length; t += 0.25) {
      const int i = int(std::lround(ci + t * std::cos(a * std::numbers::pi / 180.0)));
      const int j = int(std::lround(cj + t * std::sin(a * std::numbers::pi / 180.0)));
      m[std::size_t(((j % kN + kN) % kN) * kN + (i % kN + kN) % kN)] = 1;
    }
  return m;
}

SulcusMorphology of(const std::vector<std::uint8_t>& mask) {
  return measure_morphology(analyse_sulci(mask, kN, kN), kN, kN);
}

TEST(SulcusMorphology, ThreeArmsAt120DegreesAreAY) {
  const SulcusMorphology m = of(rays(24, 24, {90, 210, 330}, 12));
  ASSERT_EQ(m.junctions.size(), 1u);
  EXPECT_EQ(m.Y, 1);
  EXPECT_EQ(m.T + m.crossings + m.other, 0);
  for (const double g : m.junctions[0].gaps) EXPECT_NEAR(g, 120.0, 12.0);
  EXPECT_NEAR(m.junctions[0].x, 24.0, 1.5);
  EXPECT_NEAR(m.junctions[0].y, 24.0, 1.5);
  // Arms at 80, 200 and 320 degrees off a thick core: each arm's first cells
  // touch several of the junction's; its direction comes from further out.
  for (const double turn : {-10.0, 10.0, 25.0}) {
    std::vector<std::uint8_t> thick = rays(24, 24, {90 + turn, 210 + turn, 330 + turn}, 14);
    for (int j = 23; j <= 25; ++j)
      for (int i = 23; i <= 25; ++i) thick[std::size_t(j * kN + i)] = 1;
    const SulcusMorphology t = of(thick);
    ASSERT_EQ(t.junctions.size(), 1u) << turn;
    EXPECT_EQ(t.Y, 1) << turn;
    for (const double g : t.junctions[0].gaps) EXPECT_NEAR(g, 120.0, 15.0) << turn;
  }
}

TEST(SulcusMorphology, AStemOffALineIsATAndTwoLinesCrossing) {
  // A line across the box with a stem: gaps near 90, 90 and 180 degrees.
  std::vector<std::uint8_t> t = rays(0, 24, {0}, kN);
  for (const auto& [c, v] : [&] {
         std::vector<std::pair<std::size_t, std::uint8_t>> stem;
         const auto s = rays(24, 24, {270}, 12);
         for (std::size_t k = 0; k < s.size(); ++k)
           if (s[k]) stem.emplace_back(k, 1);
         return stem;
       }())
    t[c] = v;
  const SulcusMorphology mt = of(t);
  ASSERT_EQ(mt.junctions.size(), 1u);
  EXPECT_EQ(mt.T, 1);
  EXPECT_NEAR(*std::max_element(mt.junctions[0].gaps.begin(), mt.junctions[0].gaps.end()), 180.0,
              12.0);
  // Two lines across the box: one junction of four arms.
  std::vector<std::uint8_t> x = rays(0, 24, {0}, kN);
  const auto vertical = rays(24, 0, {90}, kN);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] |= vertical[k];
  const SulcusMorphology mx = of(x);
  EXPECT_EQ(mx.crossings, 1);
  EXPECT_EQ(mx.Y + mx.T, 0);
}

TEST(SulcusMorphology, DirectionsOfStraightSulci) {
  // Along x: every direction in the first bin, all near an axis.
  const SulcusMorphology along = of(rays(0, 10, {0}, kN));
  EXPECT_GT(along.directions[0] + along.directions[11], 30);
  EXPECT_DOUBLE_EQ(along.axis_share, 1.0);
  // At 45 degrees across the square box: none near an axis.
  const SulcusMorphology diagonal = of(rays(0, 0, {45}, kN * std::sqrt(2.0)));
  EXPECT_GT(diagonal.directions[2] + diagonal.directions[3], 30);
  EXPECT_DOUBLE_EQ(diagonal.axis_share, 0.0);
}

TEST(SulcusMorphology, BondOrderOfLattices) {
  // A periodic triangular lattice (4 x 4 points, spacing 1): psi_6 = 1.
  std::vector<std::pair<double, double>> triangular, square;
  const double row = std::sqrt(3.0) / 2.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      triangular.emplace_back(i + 0.5 * (j % 2), j * row);
      square.emplace_back(i, j);
    }
  const CentreArrangement t = centre_arrangement(triangular, 4.0, 4.0 * row);
  EXPECT_NEAR(t.psi6, 1.0, 1e-9);
  EXPECT_NEAR(t.nearest_mean, 1.0, 1e-9);
  EXPECT_NEAR(t.nearest_std, 0.0, 1e-6);
  // A square lattice's four nearest bonds cancel in psi_6.
  const CentreArrangement s = centre_arrangement(square, 4.0, 4.0);
  EXPECT_LT(s.psi6, 0.5);
  EXPECT_NEAR(s.nearest_mean, 1.0, 1e-9);
  // Six points: distances, but too few neighbours for psi_6.
  const std::vector<std::pair<double, double>> six(triangular.begin(), triangular.begin() + 6);
  EXPECT_TRUE(std::isnan(centre_arrangement(six, 4.0, 4.0 * row).psi6));
  EXPECT_GT(centre_arrangement(six, 4.0, 4.0 * row).nearest_mean, 0.0);
  // Fewer than two centres: nothing to measure.
  EXPECT_EQ(centre_arrangement({{1.0, 1.0}}, 4.0, 4.0).psi6, 0.0);
}

}  // namespace
}  // namespace sulci
