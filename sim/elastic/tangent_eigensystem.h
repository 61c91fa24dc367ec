#pragma once
/// @file tangent_eigensystem.h
/// The eigensystem of the neo-Hookean tangent dP/dF in closed form, from
/// the singular values of F, and the tangent with its negative modes
/// removed: the Newton minimizer's projected element blocks without a
/// numerical eigen-decomposition.
///
/// With F = U diag(s) V^T and W written in s, the nine modes are
///   three scalings U diag(w) V^T, w an eigenvector of d2W/ds_i ds_j;
///   per pair (i, j) a twist U (e_i e_j^T - e_j e_i^T) V^T / sqrt(2), with
///     value (dW/ds_i + dW/ds_j) / (s_i + s_j),
///   and a flip U (e_i e_j^T + e_j e_i^T) V^T / sqrt(2), with value
///     (dW/ds_i - dW/ds_j) / (s_i - s_j),
/// both of which reduce, for this W, to expressions without a division
/// by s_i - s_j (tangent_eigensystem.cpp).

#include <Eigen/Core>

#include "sim/core/neo_hookean.h"

namespace sulci {

/// The tangent's modes: column m of `vectors` is a unit vector over F's
/// entries (column-major, index i + 3 j for F_ij) with eigenvalue values(m).
struct TangentModes {
  Eigen::Matrix<double, 9, 9> vectors;
  Eigen::Matrix<double, 9, 1> values;
};

/// The modes of neo_hookean_tangent(F) (element_hessian.h). J must be positive.
TangentModes neo_hookean_tangent_modes(const Eigen::Matrix3d& F, const NeoHookean& material);

/// The tangent `A` at F (as neo_hookean_tangent gives it) less its
/// negative modes, A - sum over values < 0 of value q q^T: positive
/// semi-definite up to rounding (eigenvalues of order -1e-14 |A| may
/// remain), and A itself wherever A already is. J must be positive (both
/// functions throw std::domain_error otherwise).
Eigen::Matrix<double, 9, 9> remove_negative_modes(const Eigen::Matrix3d& F,
                                                  const NeoHookean& material,
                                                  const Eigen::Matrix<double, 9, 9>& A);

}  // namespace sulci
