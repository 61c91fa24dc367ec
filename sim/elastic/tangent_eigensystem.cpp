#include "sim/elastic/tangent_eigensystem.h"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace sulci {

namespace {

// F = U diag(s) V^T with s >= 0; J > 0 makes det U det V = +1, so the
// energy in s is W(s) with J = s0 s1 s2.
struct Singular {
  Eigen::Matrix3d U, V;
  Eigen::Vector3d s;
  double J, I1, alpha, K;
};

Singular decompose(const Eigen::Matrix3d& F, const NeoHookean& material) {
  // J = s0 s1 s2 holds only for det F > 0 (else det U det V = -1).
  if (!(F.determinant() > 0.0)) throw std::domain_error("the tangent's modes need J = det F > 0");
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Singular d{svd.matrixU(), svd.matrixV(), svd.singularValues(), 0.0, 0.0, 0.0, material.K};
  d.J = d.s.prod();
  d.I1 = d.s.squaredNorm();
  d.alpha = material.mu * inv_cbrt_squared(d.J);
  return d;
}

// d2W/ds_i ds_j with W = alpha/2 I1 + K (J - log J - 1) + const, alpha = mu J^(-2/3).
Eigen::Matrix3d scaling_hessian(const Singular& d) {
  const Eigen::Vector3d& s = d.s;
  Eigen::Matrix3d hs;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      hs(i, j) =
          d.alpha * ((i == j ? 1.0 + d.I1 / (3.0 * s(i) * s(i)) : 0.0) -
                     2.0 / 3.0 * (s(j) / s(i) + s(i) / s(j)) + 2.0 / 9.0 * d.I1 / (s(i) * s(j))) +
          d.K * (d.J / (s(i) * s(j)) - (i == j ? (d.J - 1.0) / (s(i) * s(i)) : 0.0));
  return hs;
}

// The pairs (i, j) of the twists and flips, and their values from
// dW/ds_i = alpha (s_i - I1 / (3 s_i)) + K (J - 1) / s_i:
// (psi_i + psi_j) / (s_i + s_j) = alpha (1 - c) + k and
// (psi_i - psi_j) / (s_i - s_j) = alpha (1 + c) - k,
// with c = I1 / (3 s_i s_j) and k = K (J - 1) / (s_i s_j).
constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};

void pair_values(const Singular& d, int p, double& twist, double& flip) {
  const int i = kPairs[p][0], j = kPairs[p][1];
  const double ss = d.s(i) * d.s(j);
  const double c = d.I1 / (3.0 * ss), k = d.K * (d.J - 1.0) / ss;
  twist = d.alpha * (1.0 - c) + k;
  flip = d.alpha * (1.0 + c) - k;
}

// vec(U M V^T) for M = (e_i e_j^T + sign e_j e_i^T) / sqrt(2).
Eigen::Matrix<double, 9, 1> pair_vector(const Singular& d, int p, double sign) {
  const int i = kPairs[p][0], j = kPairs[p][1];
  const Eigen::Matrix3d q =
      (d.U.col(i) * d.V.col(j).transpose() + sign * d.U.col(j) * d.V.col(i).transpose()) *
      (1.0 / std::sqrt(2.0));
  return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(q.data());
}

// vec(U diag(w) V^T).
Eigen::Matrix<double, 9, 1> scaling_vector(const Singular& d, const Eigen::Vector3d& w) {
  const Eigen::Matrix3d q = d.U * w.asDiagonal() * d.V.transpose();
  return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(q.data());
}

}  // namespace

TangentModes neo_hookean_tangent_modes(const Eigen::Matrix3d& F, const NeoHookean& material) {
  const Singular d = decompose(F, material);
  TangentModes out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scaling(scaling_hessian(d));
  for (int m = 0; m < 3; ++m) {
    out.vectors.col(m) = scaling_vector(d, scaling.eigenvectors().col(m));
    out.values(m) = scaling.eigenvalues()(m);
  }
  for (int p = 0; p < 3; ++p) {
    pair_values(d, p, out.values(3 + 2 * p), out.values(4 + 2 * p));
    out.vectors.col(3 + 2 * p) = pair_vector(d, p, -1.0);
    out.vectors.col(4 + 2 * p) = pair_vector(d, p, 1.0);
  }
  return out;
}

Eigen::Matrix<double, 9, 9> remove_negative_modes(const Eigen::Matrix3d& F,
                                                  const NeoHookean& material,
                                                  const Eigen::Matrix<double, 9, 9>& A) {
  // Only the negative modes' vectors are made; the scalings are decomposed
  // only when their 3 x 3 matrix is not positive definite.
  const Singular d = decompose(F, material);
  Eigen::Matrix<double, 9, 9> out = A;
  auto lift = [&](double value, const Eigen::Matrix<double, 9, 1>& q) {
    out.noalias() -= value * q * q.transpose();
  };
  for (int p = 0; p < 3; ++p) {
    double twist, flip;
    pair_values(d, p, twist, flip);
    if (twist < 0.0) lift(twist, pair_vector(d, p, -1.0));
    if (flip < 0.0) lift(flip, pair_vector(d, p, 1.0));
  }
  const Eigen::Matrix3d hs = scaling_hessian(d);
  const double minor2 = hs(0, 0) * hs(1, 1) - hs(0, 1) * hs(0, 1);
  if (!(hs(0, 0) > 0.0 && minor2 > 0.0 && hs.determinant() > 0.0)) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scaling(hs);
    for (int m = 0; m < 3; ++m)
      if (scaling.eigenvalues()(m) < 0.0)
        lift(scaling.eigenvalues()(m), scaling_vector(d, scaling.eigenvectors().col(m)));
  }
  return 0.5 * (out + out.transpose());
}

}  // namespace sulci
