#pragma once
/// @file psd_projection.h
/// The nearest positive semi-definite matrix to a symmetric one, for the
/// Newton minimizer's element and contact blocks.

#include <Eigen/Dense>

namespace sulci {

/// The eigen-decomposition of symmetric `m` with its negative eigenvalues
/// set to zero (the nearest PSD matrix in the Frobenius norm).
template <int N>
Eigen::Matrix<double, N, N> project_psd(const Eigen::Matrix<double, N, N>& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(m);
  const Eigen::Matrix<double, N, 1> kept = eig.eigenvalues().cwiseMax(0.0);
  return eig.eigenvectors() * kept.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace sulci
