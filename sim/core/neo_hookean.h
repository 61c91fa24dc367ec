#pragma once
/// @file neo_hookean.h
/// The compressible neo-Hookean material of the paper, eq. (1):
///   W = mu/2 (tr(F F^T) J^(-2/3) - 3) + K (J - log J - 1),
/// its first Piola-Kirchhoff stress P = dW/dF and its Cauchy stress.

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sulci {

/// J^(-2/3) for J > 0 without a libm call: a bit-level first guess of
/// J^(-1/3) refined by four Newton steps y <- y (4 - J y^3) / 3; relative error
/// below 1e-14 for J in [1e-30, 1e30]. (libm's pow is slow and, in code built for
/// AVX-512, far slower through register-state transitions.)
inline double inv_cbrt_squared(double J) {
  std::uint64_t bits;
  std::memcpy(&bits, &J, sizeof bits);
  // Exponent of J^(-1/3): -(e - bias)/3 + bias, applied to the whole word.
  bits = 0x553ef0ff289dd796ull - bits / 3;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 4; ++i) y = y * (4.0 - J * y * y * y) * (1.0 / 3.0);
  return y * y;
}

/// Shear and bulk modulus of the material.
struct NeoHookean {
  double mu = 1.0;
  double K = 30.0;

  /// Energy density per unit grown reference volume. J must be positive.
  double energy_density(const Eigen::Matrix3d& F) const {
    const double J = F.determinant();
    const double I1 = F.squaredNorm();
    return 0.5 * mu * (I1 * std::pow(J, -2.0 / 3.0) - 3.0) + K * (J - std::log(J) - 1.0);
  }

  /// P = mu J^(-2/3) (F - I1/3 F^-T) + K (J - 1) F^-T.
  Eigen::Matrix3d first_piola(const Eigen::Matrix3d& F) const {
    const double J = F.determinant();
    const double I1 = F.squaredNorm();
    const Eigen::Matrix3d FinvT = F.inverse().transpose();
    return mu * std::pow(J, -2.0 / 3.0) * (F - (I1 / 3.0) * FinvT) + K * (J - 1.0) * FinvT;
  }

  /// sigma = mu (F F^T - I1/3 I) J^(-5/3) + K (1 - 1/J) I  (supplement, Cauchy stress).
  Eigen::Matrix3d cauchy_stress(const Eigen::Matrix3d& F) const {
    const double J = F.determinant();
    const double I1 = F.squaredNorm();
    Eigen::Matrix3d s = mu * std::pow(J, -5.0 / 3.0) * (F * F.transpose());
    s.diagonal().array() += -mu * std::pow(J, -5.0 / 3.0) * I1 / 3.0 + K * (1.0 - 1.0 / J);
    return s;
  }
};

}  // namespace sulci
