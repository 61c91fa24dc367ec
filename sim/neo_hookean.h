#pragma once
/// @file neo_hookean.h
/// The compressible neo-Hookean material of the paper, eq. (1):
///   W = mu/2 (tr(F F^T) J^(-2/3) - 3) + K (J - log J - 1),
/// its first Piola-Kirchhoff stress P = dW/dF and its Cauchy stress.

#include <Eigen/Dense>
#include <cmath>

namespace sulci {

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
