#include "sim/analysis/flat_stability.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

// The whole box's Hessian at the flat state, dense, and its eigenvalues.
std::vector<double> full_spectrum(const Scenario& s) {
  const Simulation sim(s);
  const BlockSparseMatrix h = elastic_hessian(sim);
  const int n = 3 * h.rows();
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < h.rows(); ++r)
    for (std::int64_t b = h.row_start()[std::size_t(r)]; b < h.row_start()[std::size_t(r) + 1];
         ++b) {
      const int c = h.column()[std::size_t(b)];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) dense(3 * r + i, 3 * c + j) += h.value(b)[3 * i + j];
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense, Eigen::EigenvaluesOnly);
  std::vector<double> out(eig.eigenvalues().data(), eig.eigenvalues().data() + n);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FlatStability, BlochWavesGiveTheWholeBoxsSpectrum) {
  // An 8 x 6 x 4 box, squeezed unequally: every eigenvalue of its dense
  // Hessian is one of the Bloch matrices' (the reduction loses none and adds none).
  for (const double lambda : {0.9, 0.55}) {
    Scenario s = testing::small_layer(8, 6, 4, lambda, 0.0);
    s.load.lambda_y = 1.0 + 0.6 * (lambda - 1.0);
    // A box of its own (columns 1.2 a by 1.5 a): the small box keeps those spacings.
    s.mesh.side_x = 3.2;
    s.mesh.side_y = 3.0;
    const std::vector<double> full = full_spectrum(s);
    const std::vector<double> bloch =
        FlatLayerStability(s).spectrum(s.load.lambda_x, s.load.lambda_y);
    ASSERT_EQ(full.size(), bloch.size());
    const double scale = std::max(std::abs(full.front()), std::abs(full.back()));
    for (std::size_t k = 0; k < full.size(); ++k)
      EXPECT_NEAR(bloch[k], full[k], 1e-9 * scale) << "eigenvalue " << k << " at " << lambda;
    // The lowest, from half the waves (the others are their conjugates).
    EXPECT_NEAR(FlatLayerStability(s).lowest(s.load.lambda_x, s.load.lambda_y).eigenvalue,
                full.front(), 1e-9 * scale);
  }
}

TEST(FlatStability, StableWhenLightlySqueezedUnstablePastTheBiotPoint) {
  const Scenario s = testing::small_layer(16, 16, 5, 0.54, 0.0);
  const FlatLayerStability f(s);
  EXPECT_TRUE(f.stable(0.95, 0.95));
  EXPECT_GT(f.lowest(0.95, 0.95).eigenvalue, 0.0);
  EXPECT_FALSE(f.stable(0.45, 0.45));
  EXPECT_LT(f.lowest(0.45, 0.45).eigenvalue, 0.0);
  // The bisection's bracket holds the sign change.
  const StabilityThreshold t = f.threshold(1.0, 1e-3);
  EXPECT_LE(t.stable - t.unstable, 1e-3);
  // The Cholesky test and the eigenvalues agree on either side.
  EXPECT_GT(f.lowest(t.stable, t.stable).eigenvalue, 0.0);
  EXPECT_LT(t.mode.eigenvalue, 0.0);
  // A tolerance below what doubles resolve still ends.
  EXPECT_LE(f.threshold(1.0, 1e-300).stable - f.threshold(1.0, 1e-300).unstable, 1e-15);
}

TEST(FlatStability, FinerLatticesApproachTheContinuumBiotPointFromTheStableSide) {
  // Equal compression in a 4h x 4h box: the coarse lattice is stiffer than
  // the continuum, so its threshold lies below the incompressible half-space's
  // lambda = 0.544^(2/3) = 0.6665 and climbs toward it (measured: 0.528 at
  // h = 4 a, 0.615 at 8 a, 0.656 at 24 a).
  const double coarse =
      FlatLayerStability(testing::small_layer(16, 16, 5, 0.54, 0.0)).threshold(1.0, 1e-3).unstable;
  const double fine =
      FlatLayerStability(testing::small_layer(32, 32, 9, 0.54, 0.0)).threshold(1.0, 1e-3).unstable;
  EXPECT_NEAR(coarse, 0.528, 0.002);
  EXPECT_NEAR(fine, 0.615, 0.002);
  EXPECT_LT(fine, std::pow(0.544, 2.0 / 3.0));
}

TEST(FlatStability, OneShortWaveOfADeepLayerIsTheHalfSpacesProblem) {
  // Wavelength 8 a and 16 a over layers as deep as a wavelength: the
  // lattice stiffens the shorter wave, so it turns unstable later.
  FlatLayerStability short_wave(testing::small_layer(8, 8, 9, 0.54, 0.0));
  FlatLayerStability long_wave(testing::small_layer(16, 16, 17, 0.54, 0.0));
  short_wave.set_waves({{1, 0}});
  long_wave.set_waves({{1, 0}});
  const double at8 = short_wave.threshold(1.0, 1e-3).unstable;
  const double at16 = long_wave.threshold(1.0, 1e-3).unstable;
  EXPECT_LT(at8, at16);
  EXPECT_LT(at16, std::pow(0.544, 2.0 / 3.0));
  EXPECT_THROW(long_wave.set_waves({{8, 0}}), ScenarioError);
}

TEST(FlatStability, HexagonalMeshAndInvalidScenariosAreRefused) {
  Scenario s = testing::small_layer(12, 12, 5, 0.54, 0.0);
  s.mesh.kind = MeshKind::kHex;
  EXPECT_THROW(FlatLayerStability{s}, ScenarioError);
  // An odd column count would drop waves: refused as any run refuses it.
  EXPECT_THROW(FlatLayerStability{testing::small_layer(13, 12, 5, 0.54, 0.0)}, ScenarioError);
}

}  // namespace
}  // namespace sulci
