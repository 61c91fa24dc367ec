#include "sim/analysis/surface_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/homogeneous_state.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

std::vector<double> field(int nx, int ny, double box, double (*f)(double, double, double),
                          double wavelength) {
  std::vector<double> h(std::size_t(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      h[std::size_t(j) * nx + i] = f(i * box / nx, j * box / ny, wavelength);
  return h;
}

TEST(SurfaceAnalysis, DominantWavelengthOfStripesEggCratesAndAFlatSurface) {
  const double box = 48.0;
  auto stripes = [](double x, double, double L) { return 0.3 * std::sin(2 * M_PI * x / L) + 2.0; };
  auto crate = [](double x, double y, double L) {
    return std::cos(2 * M_PI * x / L) * std::cos(2 * M_PI * y / L);
  };
  auto flat = [](double, double, double) { return 1.5; };
  EXPECT_NEAR(dominant_wavelength(field(48, 48, box, stripes, 12.0), 48, 48, box, box), 12.0, 1e-6);
  EXPECT_NEAR(dominant_wavelength(field(48, 48, box, stripes, 8.0), 48, 48, box, box), 8.0, 1e-6);
  // cos cos has wave vectors (+-q, +-q): wavelength L / sqrt(2), between bins.
  EXPECT_NEAR(dominant_wavelength(field(48, 48, box, crate, 16.0), 48, 48, box, box),
              16.0 / std::sqrt(2.0), 0.3);
  EXPECT_EQ(dominant_wavelength(field(32, 32, 32.0, flat, 1.0), 32, 32, 32.0, 32.0), 0.0);
}

TEST(SurfaceAnalysis, AnisotropyTellsStripesAcrossXFromStripesAlongXAndFromIsotropicPatterns) {
  const double box = 48.0;
  auto across_x = [](double x, double, double L) { return 0.3 * std::sin(2 * M_PI * x / L); };
  auto along_x = [](double, double y, double L) { return 0.3 * std::sin(2 * M_PI * y / L); };
  auto crate = [](double x, double y, double L) {
    return std::cos(2 * M_PI * x / L) * std::cos(2 * M_PI * y / L);
  };
  auto dimples = [](double x, double y, double L) {
    return std::cos(2 * M_PI * x / L) + std::cos(2 * M_PI * y / L);
  };
  auto mostly_x = [](double x, double y, double L) {
    return std::sin(2 * M_PI * x / L) + 0.5 * std::sin(2 * M_PI * y / L);
  };
  auto flat = [](double, double, double) { return 1.5; };
  EXPECT_NEAR(wavevector_anisotropy(field(48, 48, box, across_x, 12.0), 48, 48, box, box), 1.0,
              1e-9);
  EXPECT_NEAR(wavevector_anisotropy(field(48, 48, box, along_x, 8.0), 48, 48, box, box), -1.0,
              1e-9);
  EXPECT_NEAR(wavevector_anisotropy(field(48, 48, box, crate, 16.0), 48, 48, box, box), 0.0, 1e-9);
  EXPECT_NEAR(wavevector_anisotropy(field(48, 48, box, dimples, 12.0), 48, 48, box, box), 0.0,
              1e-9);
  // Powers 1 and 1/4 at the same |q|: (1 - 1/4) / (1 + 1/4).
  EXPECT_NEAR(wavevector_anisotropy(field(48, 48, box, mostly_x, 12.0), 48, 48, box, box), 0.6,
              1e-9);
  EXPECT_EQ(wavevector_anisotropy(field(32, 32, 32.0, flat, 1.0), 32, 32, 32.0, 32.0), 0.0);
}

TEST(SurfaceAnalysis, HomogeneousStateHasUniformEnergyMapsAndAFlatProfile) {
  Scenario s = testing::small_layer(8, 6, 5, 0.7, 0.0);
  s.load.lambda_y = 0.9;
  Simulation sim(s);
  const double w = homogeneous_energy_density(NeoHookean{1.0, 30.0}, 0.7, 0.9);
  const auto map = column_energy_map(sim);
  ASSERT_EQ(map.size(), 48u);
  for (double v : map) EXPECT_NEAR(v, w, 1e-9);
  const auto depth = layer_energy_profile(sim);
  ASSERT_EQ(depth.size(), 4u);
  for (double v : depth) EXPECT_NEAR(v, w, 1e-9);
  const auto profile = surface_profile(sim, 2.0);
  ASSERT_EQ(profile.size(), 8u);
  const double top = 4.0 * vertical_stretch(NeoHookean{1.0, 30.0}, 0.7, 0.9);
  for (std::size_t i = 0; i < profile.size(); ++i) {
    EXPECT_NEAR(profile[i].z, top, 1e-12);
    EXPECT_NEAR(profile[i].x, double(i), 1e-12);
  }
  EXPECT_EQ(dominant_spacing(sim), 0.0);
}

// Energy concentrates near the free surface once sulci form (Fig. 3c): the
// top layer's density departs most from the homogeneous value.
TEST(SurfaceAnalysis, SulcifiedLayerHasItsEnergyChangesNearTheSurface) {
  Scenario s = testing::small_layer(24, 24, 7, 0.54, 0.02);
  Simulation sim(s);
  sim.advance(3000);
  const double w = homogeneous_energy_density(NeoHookean{1.0, 30.0}, 0.54, 0.54);
  const auto depth = layer_energy_profile(sim);
  EXPECT_GT(std::abs(depth.back() - w), 3 * std::abs(depth.front() - w));
  const double spacing = dominant_spacing(sim);
  EXPECT_GT(spacing, 0.5);  // in h; the box is 4 h wide
  EXPECT_LT(spacing, 4.01);
}

}  // namespace
}  // namespace sulci
