#include "sim/contact/contact_hessian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

#include "sim/core/random.h"

namespace sulci {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
const ContactParams kParams{30.0, 1.0 / 3.0, 0.25, 0.08};

struct Pair {
  bool vertex_triangle;
  Vec3 x[4];
  std::string what;
};

// Minus the pair's forces from the contact model's own kernels.
Vec12 force_gradient(const Pair& p) {
  const PairContact c = p.vertex_triangle
                            ? vertex_triangle_contact(p.x[0], p.x[1], p.x[2], p.x[3], kParams)
                            : edge_edge_contact(p.x[0], p.x[1], p.x[2], p.x[3], kParams);
  Vec12 g;
  for (int k = 0; k < 4; ++k) g.segment<3>(3 * k) = -c.force.col(k);
  return g;
}

// Pairs in each region of the closest-point search, some near the end of
// the range (d = 0.3 of d_c = 1/3) and some close to a region's border.
std::vector<Pair> pairs() {
  const Vec3 a(0, 0, 0), b(1, 0.1, 0.05), c(0.2, 1, -0.1);
  SplitMix64 rng(5);
  auto jitter = [&](Vec3 v) { return Vec3(v + 0.01 * Vec3(rng.symmetric(), rng.symmetric(), 0)); };
  std::vector<Pair> out;
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 in_face = 0.3 * a + 0.4 * b + 0.3 * c;
  out.push_back({true, {in_face + 0.2 * n, a, b, c}, "vertex over the face"});
  out.push_back({true, {in_face + 0.3 * n, a, b, c}, "vertex over the face near the range"});
  out.push_back({true,
                 {0.5 * (a + b) - 0.15 * (c - a).normalized() + 0.05 * n, a, b, c},
                 "vertex beside an edge"});
  out.push_back({true,
                 {0.5 * (a + b) + 0.01 * (c - a) + 0.1 * n, a, b, c},
                 "vertex over the face just inside an edge"});
  out.push_back({true, {a - Vec3(0.15, 0.15, -0.05), a, b, c}, "vertex beside a corner"});
  out.push_back(
      {true, {a - Vec3(0.2, 0.2, 0.1), a, b, c}, "vertex beside a corner near the range"});
  out.push_back(
      {false,
       {Vec3(0.5, -0.5, 0.2), Vec3(0.4, 0.6, 0.25), jitter(Vec3(0, 0, 0)), Vec3(1, 0.1, 0)},
       "crossing edges"});
  out.push_back({false,
                 {Vec3(0.5, -0.5, 0.31), Vec3(0.45, 0.6, 0.32), Vec3(0, 0, 0), Vec3(1, 0.1, 0)},
                 "crossing edges near the range"});
  out.push_back({false,
                 {Vec3(1.1, -0.5, 0.1), Vec3(1.2, 0.6, 0.15), Vec3(0, 0, 0), Vec3(1, 0.1, 0)},
                 "edge beside an end of the other"});
  out.push_back({false,
                 {Vec3(1.1, 0.2, 0.1), Vec3(1.5, 0.6, 0.15), Vec3(0, 0, 0), Vec3(1, 0.1, 0)},
                 "ends closest"});
  // sin^2 of the angle 2e-4 and 8e-4: inside the parallel weight's soft range.
  out.push_back({false,
                 {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.2, 0.1), Vec3(1.3, 0.21, 0.11)},
                 "nearly parallel edges"});
  out.push_back({false,
                 {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.25, 0.05), Vec3(1.3, 0.27, 0.07)},
                 "nearly parallel edges, weight near 1"});
  return out;
}

TEST(ContactHessian, GradientIsMinusThePairForces) {
  for (const Pair& p : pairs()) {
    const PairHessian h = pair_hessian(p.vertex_triangle, p.x, kParams, false);
    ASSERT_LT(h.distance, kParams.range) << p.what;
    EXPECT_GT(h.energy, 0.0) << p.what;
    EXPECT_LT((h.gradient - force_gradient(p)).norm(), 1e-12 * h.gradient.norm()) << p.what;
  }
}

TEST(ContactHessian, MatchesCentralDifferencesOfTheForces) {
  for (const Pair& p : pairs()) {
    const PairHessian h = pair_hessian(p.vertex_triangle, p.x, kParams, false);
    Mat12 fd;
    const double step = 1e-6;
    for (int c = 0; c < 12; ++c) {
      Pair plus = p, minus = p;
      plus.x[c / 3][c % 3] += step;
      minus.x[c / 3][c % 3] -= step;
      fd.col(c) = (force_gradient(plus) - force_gradient(minus)) / (2 * step);
    }
    EXPECT_LT((h.hessian - fd).norm(), 1e-5 * h.hessian.norm()) << p.what;
  }
}

TEST(ContactHessian, ProjectedBlocksArePsdAndUnchangedWherePsd) {
  int indefinite = 0;
  for (const Pair& p : pairs()) {
    const PairHessian raw = pair_hessian(p.vertex_triangle, p.x, kParams, false);
    const PairHessian psd = pair_hessian(p.vertex_triangle, p.x, kParams, true);
    const Eigen::SelfAdjointEigenSolver<Mat12> eig(raw.hessian), projected(psd.hessian);
    const double scale = raw.hessian.norm();
    EXPECT_GE(projected.eigenvalues().minCoeff(), -1e-9 * scale) << p.what;
    if (eig.eigenvalues().minCoeff() >= 0.0)
      EXPECT_LT((raw.hessian - psd.hessian).norm(), 1e-9 * scale) << p.what;
    else
      ++indefinite;
    // The penalty pushes along the separation: that direction keeps its stiffness.
    EXPECT_GT(psd.hessian.norm(), 0.0) << p.what;
  }
  // The repulsion's curvature term makes most pairs indefinite.
  EXPECT_GT(indefinite, 3);
}

TEST(ContactHessian, PairsOutOfRangeGiveNothing) {
  const Vec3 x[4] = {Vec3(0.3, 0.3, 0.34), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const PairHessian h = pair_hessian(true, x, kParams, true);
  EXPECT_EQ(h.energy, 0.0);
  EXPECT_EQ(h.hessian.norm(), 0.0);
}

TEST(ContactHessian, EnteringBlockIsTheGaussNewtonBlockInRangeAndContinuesPastIt) {
  for (const Pair& p : pairs()) {
    const PairHessian h = pair_hessian(p.vertex_triangle, p.x, kParams, false);
    const Mat12 e = pair_entering_block(p.vertex_triangle, p.x, kParams);
    EXPECT_LT((e - h.gauss_newton).norm(), 1e-12 * h.gauss_newton.norm()) << p.what;
  }
  // Past the range: rank one, the penalty's curvature 2 K / d_c^2 along the
  // unit gradient of the separation (|grad d|^2 = 1 + |w|^2 of the triangle's
  // weights: here a vertex over a corner, so 2).
  const Vec3 x[4] = {Vec3(0, 0, 0.4), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const Mat12 e = pair_entering_block(true, x, kParams);
  const double curvature = 2.0 * kParams.stiffness / (kParams.range * kParams.range);
  EXPECT_NEAR(e.trace(), 2.0 * curvature, 1e-9 * curvature);
  EXPECT_NEAR(e(2, 2), curvature, 1e-9 * curvature);
  EXPECT_NEAR(e(2, 5), -curvature, 1e-9 * curvature);
  const Eigen::SelfAdjointEigenSolver<Mat12> eig(e);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * curvature);
  EXPECT_EQ(pair_hessian(true, x, kParams, false).hessian.norm(), 0.0);
}

}  // namespace
}  // namespace sulci
