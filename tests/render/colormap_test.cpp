#include "render/colormap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sulci {
namespace {

TEST(Colormap, LightnessRisesInEqualSteps) {
  // L* = 20 + 72 i/255 for entry i, up to the rounding of 8-bit channels
  // (steps are 0.28, rounding moves L* by up to ~0.2).
  const auto& table = colormap_table();
  for (std::size_t i = 0; i < table.size(); ++i)
    EXPECT_NEAR(lightness_of(table[i]), 20.0 + 72.0 * double(i) / 255.0, 0.35) << "entry " << i;
  for (std::size_t i = 4; i < table.size(); ++i)
    EXPECT_GT(lightness_of(table[i]), lightness_of(table[i - 4])) << "entry " << i;
}

TEST(Colormap, LookupClampsAndPicksTheNearestEntry) {
  const auto& table = colormap_table();
  auto same = [](Rgb8 a, Rgb8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
  EXPECT_TRUE(same(colormap_color(-1.0), table[0]));
  EXPECT_TRUE(same(colormap_color(2.0), table[255]));
  EXPECT_TRUE(same(colormap_color(0.5), table[128]));
  EXPECT_TRUE(same(colormap_color(std::nan("")), table[0]));
}

}  // namespace
}  // namespace sulci
