#include "sim/core/homogeneous_state.h"

#include <gtest/gtest.h>

namespace sulci {
namespace {

TEST(HomogeneousState, VerticalStretchZeroesNormalStress) {
  for (double K : {2.0, 10.0, 30.0, 1000.0})
    for (double lx : {0.5, 0.54, 0.7, 1.0, 1.2})
      for (double ly : {0.54, 0.8, 1.0}) {
        const NeoHookean m{1.0, K};
        const double lz = vertical_stretch(m, lx, ly);
        const Eigen::Matrix3d F = Eigen::Vector3d(lx, ly, lz).asDiagonal();
        EXPECT_NEAR(m.cauchy_stress(F)(2, 2), 0.0, 1e-12 * K) << K << " " << lx << " " << ly;
      }
}

TEST(HomogeneousState, UnstretchedLayerIsStressFree) {
  const NeoHookean m{1.0, 30.0};
  EXPECT_NEAR(vertical_stretch(m, 1.0, 1.0), 1.0, 1e-14);
  EXPECT_NEAR(homogeneous_energy_density(m, 1.0, 1.0), 0.0, 1e-14);
}

TEST(HomogeneousState, NearlyIncompressibleLayerKeepsItsVolume) {
  const NeoHookean m{1.0, 1e6};
  const double lz = vertical_stretch(m, 0.54, 0.54);
  EXPECT_NEAR(0.54 * 0.54 * lz, 1.0, 1e-5);
}

TEST(HomogeneousState, CompressionStoresEnergy) {
  const NeoHookean m{1.0, 30.0};
  EXPECT_GT(homogeneous_energy_density(m, 0.54, 0.54), homogeneous_energy_density(m, 0.7, 0.7));
  EXPECT_GT(homogeneous_energy_density(m, 0.7, 0.7), 0.0);
}

}  // namespace
}  // namespace sulci
