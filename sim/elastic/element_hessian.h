#pragma once
/// @file element_hessian.h
/// Second derivatives of a tetrahedron's neo-Hookean energy with respect to
/// its four vertices, for the Newton minimizer (sim/dynamics/newton_minimizer.h).

#include <Eigen/Core>

#include "sim/core/neo_hookean.h"

namespace sulci {

/// The 12 x 12 Hessian of a tetrahedron's energy vol W(Ds Dm^-1), rows and
/// columns ordered vertex by vertex (x, y, z of vertex 0, then vertex 1 ...):
/// the derivative of minus tet_elastic()'s forces. With `project`, the block
/// is made positive semi-definite by removing the material tangent's
/// negative modes, found in closed form (tangent_eigensystem.h): vol B^T
/// A+ B for the linear map B from the vertices to F. It equals the exact
/// block wherever the tangent is PSD. (It is not the nearest PSD matrix to
/// the 12 x 12 block, which would need a numerical eigen-decomposition per
/// element, measured 5 times the cost.) An inverted element (J <= 0) gives zero.
Eigen::Matrix<double, 12, 12> tet_hessian(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv,
                                          double volume, const NeoHookean& material, bool project);

/// Several at once, sharing the tangent's work (any may be null): the
/// exact block, the projected one, and a positive semi-definite surrogate
/// that needs no eigen-decomposition, from the tangent's two PSD terms
/// alpha I + (2/9 alpha I1 + K J) vec(F^-T) vec(F^-T)^T (shear and bulk
/// stiffness at the current state; the preconditioner's matrix).
void tet_hessians(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv, double volume,
                  const NeoHookean& material, Eigen::Matrix<double, 12, 12>* exact,
                  Eigen::Matrix<double, 12, 12>* projected,
                  Eigen::Matrix<double, 12, 12>* surrogate = nullptr);

/// dP/dF of the material as a 9 x 9 matrix over F's entries in column-major
/// order (index i + 3 j for F_ij): the tangent of NeoHookean::first_piola.
Eigen::Matrix<double, 9, 9> neo_hookean_tangent(const Eigen::Matrix3d& F,
                                                const NeoHookean& material);

}  // namespace sulci
