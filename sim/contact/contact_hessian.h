#pragma once
/// @file contact_hessian.h
/// Second derivatives of one contact pair's penalty, for the Newton
/// minimizer. The pair's distance is the minimum of |sum_k w_k(theta) x_k|
/// over the closest-point parameters theta (barycentric weights of the
/// triangle, or the two segment parameters); where some of them sit on a
/// bound (an edge or corner is closest) they are held there. With the
/// active ones free, f = |r|^2 / 2 has the exact Hessian
///   f_xx - f_x(theta) f_(theta theta)^-1 f_(theta)x
/// by the implicit function theorem, and the penalty's follows by the chain rule.

#include <Eigen/Core>

#include "sim/contact/contact_model.h"

namespace sulci {

/// One pair's penalty, its gradient and its Hessian over the four corners
/// (12 coordinates, corner by corner: p, a, b, c or p0, p1, q0, q1).
struct PairHessian {
  double distance = 0.0;
  double energy = 0.0;
  Eigen::Matrix<double, 12, 1> gradient = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 12, 12> hessian = Eigen::Matrix<double, 12, 12>::Zero();
  /// The Gauss-Newton part E''(d) grad d grad d^T (an edge-edge pair's times
  /// its parallel weight): positive semi-definite with no projection (the
  /// preconditioner's block).
  Eigen::Matrix<double, 12, 12> gauss_newton = Eigen::Matrix<double, 12, 12>::Zero();
};

/// The pair of corners (unwrapped: periods already added) as
/// vertex_triangle_contact or edge_edge_contact see it. With `project` the
/// Hessian is made positive semi-definite (negative eigenvalues set to 0).
/// Pairs at or past the range, or at zero distance, give zeros.
PairHessian pair_hessian(bool vertex_triangle, const Eigen::Vector3d (&corners)[4],
                         const ContactParams& params, bool project);

/// The penalty's curvature 2 K a^3 / d_c^2 times grad d grad d^T for a pair
/// at any separation (past the range too): the block the pair would carry
/// once a step brought it into range. Zero at zero distance.
Eigen::Matrix<double, 12, 12> pair_entering_block(bool vertex_triangle,
                                                  const Eigen::Vector3d (&corners)[4],
                                                  const ContactParams& params);

}  // namespace sulci
