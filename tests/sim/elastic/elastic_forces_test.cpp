#include "sim/elastic/elastic_forces.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "sim/core/random.h"

namespace sulci {
namespace {

// A random tetrahedron: a reference shape with positive volume, a growth and
// a deformed configuration near a random affine map of the grown shape.
struct RandomTet {
  Eigen::Matrix3d dm_inv;
  double volume;
  Eigen::Matrix<double, 3, 4> x;  // deformed vertices
};

RandomTet make_random_tet(SplitMix64& rng) {
  RandomTet t;
  Eigen::Matrix3d X;
  do {
    for (int i = 0; i < 9; ++i) X(i) = rng.symmetric();
  } while (X.determinant() < 0.2);
  const Eigen::Vector3d g(0.5 + rng.uniform() * 1.5, 0.5 + rng.uniform() * 1.5,
                          0.7 + rng.uniform());
  const Eigen::Matrix3d dm = g.asDiagonal() * X;
  t.dm_inv = dm.inverse();
  t.volume = dm.determinant() / 6.0;
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 9; ++i) F(i) += 0.3 * rng.symmetric();
  const Eigen::Matrix3d ds = F * dm;
  t.x.col(0) = Eigen::Vector3d(rng.symmetric(), rng.symmetric(), rng.symmetric());
  for (int v = 1; v < 4; ++v) t.x.col(v) = t.x.col(0) + ds.col(v - 1);
  return t;
}

Eigen::Matrix3d edges(const Eigen::Matrix<double, 3, 4>& x) {
  Eigen::Matrix3d ds;
  for (int v = 1; v < 4; ++v) ds.col(v - 1) = x.col(v) - x.col(0);
  return ds;
}

TEST(ElasticForces, ForcesAreMinusEnergyGradientByCentralDifferences) {
  SplitMix64 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    RandomTet t = make_random_tet(rng);
    const NeoHookean mat{1.0 + rng.uniform(), 1.0 + 40.0 * rng.uniform()};
    const TetResult r = tet_elastic(edges(t.x), t.dm_inv, t.volume, mat);
    ASSERT_GT(r.J, 0.0);
    const double h = 1e-6;
    for (int v = 0; v < 4; ++v)
      for (int d = 0; d < 3; ++d) {
        auto xp = t.x, xm = t.x;
        xp(d, v) += h;
        xm(d, v) -= h;
        const double ep = tet_elastic(edges(xp), t.dm_inv, t.volume, mat).energy;
        const double em = tet_elastic(edges(xm), t.dm_inv, t.volume, mat).energy;
        const double fd = -(ep - em) / (2 * h);
        EXPECT_NEAR(r.force(d, v), fd, 1e-6 * (1.0 + std::abs(fd)))
            << "trial " << trial << " v " << v;
      }
  }
}

TEST(ElasticForces, EnergyMatchesMaterialDensityTimesGrownVolume) {
  SplitMix64 rng(7);
  RandomTet t = make_random_tet(rng);
  const NeoHookean mat{1.0, 30.0};
  const Eigen::Matrix3d ds = edges(t.x);
  const TetResult r = tet_elastic(ds, t.dm_inv, t.volume, mat);
  EXPECT_NEAR(r.energy, t.volume * mat.energy_density(ds * t.dm_inv), 1e-12 * std::abs(r.energy));
}

TEST(ElasticForces, FirstPiolaMatchesMaterialAndCauchyStress) {
  SplitMix64 rng(9);
  const NeoHookean mat{1.3, 12.0};
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 9; ++i) F(i) += 0.3 * rng.symmetric();
    // sigma = P F^T / J
    const Eigen::Matrix3d sigma = mat.first_piola(F) * F.transpose() / F.determinant();
    EXPECT_LT((sigma - mat.cauchy_stress(F)).norm(), 1e-12 * (1.0 + sigma.norm()));
  }
}

// The supplement's construction: traction -sigma n_i on each deformed face
// (n_i outward, length = area), shared equally by its three vertices.
Eigen::Matrix<double, 3, 4> face_traction_forces(const Eigen::Matrix<double, 3, 4>& x,
                                                 const Eigen::Matrix3d& sigma) {
  static constexpr int faces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  Eigen::Matrix<double, 3, 4> f = Eigen::Matrix<double, 3, 4>::Zero();
  const Eigen::Vector3d centroid = x.rowwise().mean();
  for (const auto& face : faces) {
    const Eigen::Vector3d a = x.col(face[0]), b = x.col(face[1]), c = x.col(face[2]);
    Eigen::Vector3d n = 0.5 * (b - a).cross(c - a);
    if (n.dot(a - centroid) < 0) n = -n;
    const Eigen::Vector3d s = -sigma * n;
    for (int v : face) f.col(v) += s / 3.0;
  }
  return f;
}

TEST(ElasticForces, PiolaForcesEqualSupplementFaceTractions) {
  SplitMix64 rng(11);
  const NeoHookean mat{1.0, 30.0};
  for (int trial = 0; trial < 20; ++trial) {
    RandomTet t = make_random_tet(rng);
    const Eigen::Matrix3d F = edges(t.x) * t.dm_inv;
    const auto piola = tet_elastic(edges(t.x), t.dm_inv, t.volume, mat).force;
    const auto traction = face_traction_forces(t.x, mat.cauchy_stress(F));
    EXPECT_LT((piola - traction).norm(), 1e-10 * (1.0 + piola.norm())) << "trial " << trial;
  }
}

TEST(ElasticForces, ViscousForcesEqualFaceTractionsAndDissipate) {
  SplitMix64 rng(13);
  const double eta = 0.7;
  for (int trial = 0; trial < 20; ++trial) {
    RandomTet t = make_random_tet(rng);
    Eigen::Matrix<double, 3, 4> vel;
    for (int i = 0; i < 12; ++i) vel(i) = rng.symmetric();
    const Eigen::Matrix3d ds = edges(t.x), dv = edges(vel);
    const auto f = tet_viscous(ds, dv, eta);
    const Eigen::Matrix3d l = dv * ds.inverse();
    const Eigen::Matrix3d sigma = eta * 0.5 * (l + l.transpose());
    EXPECT_LT((f - face_traction_forces(t.x, sigma)).norm(), 1e-10 * (1.0 + f.norm()));
    EXPECT_LT((f.array() * vel.array()).sum(), 0.0) << "viscous power must be negative";
  }
}

TEST(ElasticForces, ViscousForcesVanishForRigidMotion) {
  SplitMix64 rng(17);
  RandomTet t = make_random_tet(rng);
  const Eigen::Vector3d omega(0.3, -1.2, 0.8), u(1.0, 2.0, -0.5);
  Eigen::Matrix<double, 3, 4> vel;
  for (int v = 0; v < 4; ++v) vel.col(v) = u + omega.cross(t.x.col(v));
  const auto f = tet_viscous(edges(t.x), edges(vel), 2.0);
  EXPECT_LT(f.norm(), 1e-12);
}

TEST(ElasticForces, InvertedElementIsFlaggedWithoutForce) {
  Eigen::Matrix3d ds = Eigen::Matrix3d::Identity();
  ds(2, 2) = -0.5;
  const TetResult r = tet_elastic(ds, Eigen::Matrix3d::Identity(), 1.0 / 6.0, NeoHookean{});
  EXPECT_LE(r.J, 0.0);
  EXPECT_EQ(r.force.norm(), 0.0);
}

}  // namespace
}  // namespace sulci
