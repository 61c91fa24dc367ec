#pragma once
/// @file surface_geometry.h
/// Closest points between surface features, for the contact model, and an
/// separating-axis triangle-triangle intersection test, for counting
/// interpenetrations.

#include <Eigen/Core>

#include "sim/contact/contact_pair_batch.h"

namespace sulci {

/// One pair (vertex p and triangle a, b, c; or edges p0-p1 and q0-q1)
/// through the batch kernels of sim/contact/contact_pair_batch.h: its result in lane 0 of
/// `out`, energies and forces with `penalty`.
void evaluate_one_pair(bool vertex_triangle, const Eigen::Vector3d (&corners)[4],
                       const PenaltyParams* penalty, PairBatchResult& out);

/// Closest point on triangle (a, b, c) to p, as barycentric weights w
/// (q = w0 a + w1 b + w2 c, all w >= 0, summing to 1).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Parameters (s, t) in [0, 1] of the closest points p0 + s (p1 - p0) and
/// q0 + t (q1 - q0) of two segments. Parallel segments get one of their
/// closest pairs.
Eigen::Vector2d closest_points_of_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                           const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// Whether two triangles that share no vertex meet (touching counts): no
/// separating axis parts them. The axes include the edges' in-plane
/// normals, so the answer holds for nearly coplanar pairs (a refined
/// surface has them by construction), where orientation signs would depend
/// on rounding.
bool triangles_intersect(const Eigen::Vector3d t[3], const Eigen::Vector3d u[3]);

}  // namespace sulci
