#include "sim/elastic/element_hessian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "sim/core/psd_projection.h"
#include "sim/core/random.h"
#include "sim/elastic/elastic_forces.h"
#include "sim/elastic/tangent_eigensystem.h"

namespace sulci {
namespace {

using Mat12 = Eigen::Matrix<double, 12, 12>;

// A reference shape grown as in a compressed layer and deformed near a
// random affine map of it, vertices in the columns.
struct Element {
  Eigen::Matrix3d dm_inv;
  double volume;
  Eigen::Matrix<double, 3, 4> x;
};

Element random_element(SplitMix64& rng, double noise) {
  Element e;
  Eigen::Matrix3d X;
  do {
    for (int i = 0; i < 9; ++i) X(i) = rng.symmetric();
  } while (X.determinant() < 0.2);
  const Eigen::Vector3d g(1.0 / 0.54, 1.0 / 0.54, 1.0);
  const Eigen::Matrix3d dm = g.asDiagonal() * X;
  e.dm_inv = dm.inverse();
  e.volume = dm.determinant() / 6.0;
  Eigen::Matrix3d F;
  do {
    F = Eigen::Vector3d(0.54, 0.54, 3.0).asDiagonal();
    for (int i = 0; i < 9; ++i) F(i) += noise * rng.symmetric();
  } while (F.determinant() < 0.1);
  const Eigen::Matrix3d ds = F * dm;
  e.x.col(0).setZero();
  for (int v = 1; v < 4; ++v) e.x.col(v) = ds.col(v - 1);
  return e;
}

Eigen::Matrix3d edges(const Eigen::Matrix<double, 3, 4>& x) {
  Eigen::Matrix3d ds;
  for (int v = 1; v < 4; ++v) ds.col(v - 1) = x.col(v) - x.col(0);
  return ds;
}

// Minus the forces, vertex by vertex.
Eigen::Matrix<double, 12, 1> gradient(const Element& e, const Eigen::Matrix<double, 3, 4>& x,
                                      const NeoHookean& m) {
  const TetResult r = tet_elastic(edges(x), e.dm_inv, e.volume, m, false);
  Eigen::Matrix<double, 12, 1> g;
  for (int v = 0; v < 4; ++v) g.segment<3>(3 * v) = -r.force.col(v);
  return g;
}

TEST(ElementHessian, MatchesCentralDifferencesOfTheForces) {
  SplitMix64 rng(7);
  const NeoHookean m{1.0, 30.0};
  for (int trial = 0; trial < 40; ++trial) {
    const Element e = random_element(rng, trial < 20 ? 0.1 : 0.4);
    const Mat12 H = tet_hessian(edges(e.x), e.dm_inv, e.volume, m, false);
    Mat12 fd;
    const double h = 1e-6;
    for (int c = 0; c < 12; ++c) {
      Eigen::Matrix<double, 3, 4> xp = e.x, xm = e.x;
      xp(c % 3, c / 3) += h;
      xm(c % 3, c / 3) -= h;
      fd.col(c) = (gradient(e, xp, m) - gradient(e, xm, m)) / (2 * h);
    }
    EXPECT_LT((H - fd).norm(), 1e-6 * H.norm()) << "trial " << trial;
    EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm());
  }
}

TEST(ElementHessian, ProjectedBlockAddsOnlyPositiveCurvatureToTheExactOne) {
  SplitMix64 rng(11);
  const NeoHookean m{1.0, 30.0};
  int indefinite = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const Element e = random_element(rng, 0.3);
    const Mat12 H = tet_hessian(edges(e.x), e.dm_inv, e.volume, m, false);
    const Mat12 P = tet_hessian(edges(e.x), e.dm_inv, e.volume, m, true);
    const Eigen::SelfAdjointEigenSolver<Mat12> eig(H);
    indefinite += eig.eigenvalues().minCoeff() < -1e-9 * H.norm();
    // PSD, and P - H is PSD too: only the negative modes were lifted, so
    // P is at least as far from H as the nearest PSD matrix.
    const Eigen::SelfAdjointEigenSolver<Mat12> projected(P);
    EXPECT_GE(projected.eigenvalues().minCoeff(), -1e-9 * H.norm()) << "trial " << trial;
    const Eigen::SelfAdjointEigenSolver<Mat12> lift(P - H);
    EXPECT_GE(lift.eigenvalues().minCoeff(), -1e-9 * H.norm()) << "trial " << trial;
    const double nearest = (project_psd<12>(H) - H).norm();
    EXPECT_GE((P - H).norm(), nearest - 1e-9 * H.norm());
    worst = std::max(worst, (P - H).norm() / nearest);
    // Translations stay free of energy.
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Matrix<double, 12, 1> t = Eigen::Matrix<double, 12, 1>::Zero();
      for (int v = 0; v < 4; ++v) t(3 * v + axis) = 1.0;
      EXPECT_LT((P * t).norm(), 1e-9 * P.norm());
    }
  }
  // Compressed elements are indefinite (their rotations release stress):
  // the projection is exercised, not skipped.
  EXPECT_GT(indefinite, 10);
  std::printf(
      "projected block's distance from the exact one: at most %.1f times the nearest PSD's\n",
      worst);
}

TEST(ElementHessian, ProjectedBlockIsTheExactOneWhereTheTangentIsPsd) {
  // Slightly dilated elements have a PSD tangent: the pressure K (J - 1)
  // stiffens the twists and, while smaller than the shear, keeps the flips.
  SplitMix64 rng(5);
  const NeoHookean m{1.0, 30.0};
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3d F = 1.01 * Eigen::Matrix3d::Identity();
    for (int i = 0; i < 9; ++i) F(i) += 0.005 * rng.symmetric();
    const TangentModes modes = neo_hookean_tangent_modes(F, m);
    ASSERT_GE(modes.values.minCoeff(), 0.0) << "trial " << trial;
    const Eigen::Matrix3d dm_inv = Eigen::Matrix3d::Identity();
    const Mat12 H = tet_hessian(F, dm_inv, 1.0 / 6.0, m, false);
    const Mat12 P = tet_hessian(F, dm_inv, 1.0 / 6.0, m, true);
    EXPECT_LT((P - H).norm(), 1e-13 * H.norm()) << "trial " << trial;
  }
}

TEST(TangentEigensystem, RemovingNegativeModesClampsEachKindOfMode) {
  // Compressed and dilated elements: negative twists (compression), flips
  // (pressure under dilation) and scalings (a shear-stiffened dilatation)
  // each occur, and each is lifted exactly as the full eigensystem says.
  SplitMix64 rng(29);
  const NeoHookean m{1.0, 30.0};
  int twists = 0, flips = 0, scalings = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d F;
    do {
      const double d = 0.4 + 1.2 * (trial % 10) / 9.0;
      F = d * Eigen::Matrix3d::Identity();
      for (int i = 0; i < 9; ++i) F(i) += 0.4 * rng.symmetric();
    } while (F.determinant() < 0.05);
    const Eigen::Matrix<double, 9, 9> A = neo_hookean_tangent(F, m);
    const TangentModes modes = neo_hookean_tangent_modes(F, m);
    for (int k = 0; k < 9; ++k)
      if (modes.values(k) < 0.0) (k < 3 ? scalings : k % 2 == 1 ? twists : flips) += 1;
    const Eigen::Matrix<double, 9, 1> kept = modes.values.cwiseMax(0.0);
    const Eigen::Matrix<double, 9, 9> clamped =
        modes.vectors * kept.asDiagonal() * modes.vectors.transpose();
    EXPECT_LT((remove_negative_modes(F, m, A) - clamped).norm(), 1e-11 * A.norm())
        << "trial " << trial;
  }
  EXPECT_GT(twists, 20);
  EXPECT_GT(flips, 20);
  EXPECT_GT(scalings, 0);
  EXPECT_THROW(neo_hookean_tangent_modes(-Eigen::Matrix3d::Identity(), m), std::domain_error);
}

TEST(TangentEigensystem, ModesRebuildTheTangent) {
  // Random F, and F with repeated singular values (a laterally compressed
  // layer: s = 0.54, 0.54, 3.43) turned by random rotations.
  SplitMix64 rng(23);
  const NeoHookean m{1.3, 12.0};
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::Matrix3d F;
    if (trial % 2 == 0) {
      do {
        F = Eigen::Matrix3d::Identity();
        for (int i = 0; i < 9; ++i) F(i) += 0.5 * rng.symmetric();
      } while (F.determinant() < 0.1);
    } else {
      Eigen::Matrix3d X;
      for (int i = 0; i < 9; ++i) X(i) = rng.symmetric();
      const Eigen::HouseholderQR<Eigen::Matrix3d> qr(X);
      Eigen::Matrix3d R = qr.householderQ();
      if (R.determinant() < 0.0) R.col(0) *= -1.0;
      const double d = trial % 4 == 1 ? 0.54 : 1.0;
      F = R * Eigen::Vector3d(d, d, 1.0 / (d * d)).asDiagonal() * R.transpose();
    }
    const Eigen::Matrix<double, 9, 9> A = neo_hookean_tangent(F, m);
    const TangentModes modes = neo_hookean_tangent_modes(F, m);
    const Eigen::Matrix<double, 9, 9> rebuilt =
        modes.vectors * modes.values.asDiagonal() * modes.vectors.transpose();
    EXPECT_LT((rebuilt - A).norm(), 1e-12 * A.norm()) << "trial " << trial;
    EXPECT_LT((modes.vectors.transpose() * modes.vectors - Eigen::Matrix<double, 9, 9>::Identity())
                  .norm(),
              1e-12);
    // The same spectrum as a numerical eigen-decomposition.
    Eigen::Matrix<double, 9, 1> values = modes.values;
    std::sort(values.data(), values.data() + 9);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(0.5 * (A + A.transpose()));
    EXPECT_LT((values - eig.eigenvalues()).norm(), 1e-10 * A.norm()) << "trial " << trial;
  }
}

TEST(ElementHessian, TangentIsTheDerivativeOfTheFirstPiola) {
  SplitMix64 rng(3);
  const NeoHookean m{1.3, 12.0};
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 9; ++i) F(i) += 0.3 * rng.symmetric();
  const Eigen::Matrix<double, 9, 9> A = neo_hookean_tangent(F, m);
  const double h = 1e-6;
  for (int c = 0; c < 9; ++c) {
    Eigen::Matrix3d Fp = F, Fm = F;
    Fp(c) += h;
    Fm(c) -= h;
    const Eigen::Matrix3d dP = (m.first_piola(Fp) - m.first_piola(Fm)) / (2 * h);
    for (int r = 0; r < 9; ++r) EXPECT_NEAR(A(r, c), dP(r), 1e-6 * A.norm());
  }
}

TEST(ElementHessian, InvertedElementGivesZero) {
  Eigen::Matrix3d ds = Eigen::Matrix3d::Identity();
  ds(2, 2) = -1.0;
  EXPECT_EQ(tet_hessian(ds, Eigen::Matrix3d::Identity(), 1.0 / 6, NeoHookean{}, true).norm(), 0.0);
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

TEST(ElementHessian, SurrogateIsPsdAndCarriesTheShearAndBulkStiffness) {
  SplitMix64 rng(19);
  const NeoHookean m{1.0, 30.0};
  for (int trial = 0; trial < 20; ++trial) {
    const Element e = random_element(rng, 0.3);
    Mat12 exact, surrogate;
    tet_hessians(edges(e.x), e.dm_inv, e.volume, m, &exact, nullptr, &surrogate);
    EXPECT_LT((exact - tet_hessian(edges(e.x), e.dm_inv, e.volume, m, false)).norm(),
              1e-12 * exact.norm());
    const Eigen::SelfAdjointEigenSolver<Mat12> eig(surrogate);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * surrogate.norm());
    // Its largest eigenvalue (the bulk mode) is on the exact Hessian's scale
    // (measured 0.42 to 1.7 times it on these compressed elements): a
    // preconditioner, not an approximation.
    const Eigen::SelfAdjointEigenSolver<Mat12> ex(exact);
    const double ratio = eig.eigenvalues().maxCoeff() / ex.eigenvalues().maxCoeff();
    EXPECT_GT(ratio, 0.25);
    EXPECT_LT(ratio, 4.0);
  }
}

}  // namespace
}  // namespace sulci
