#include "sim/contact/surface_geometry.h"

#include <Eigen/Dense>
#include <algorithm>

namespace sulci {

void evaluate_one_pair(bool vertex_triangle, const Eigen::Vector3d (&corners)[4],
                       const PenaltyParams* penalty, PairBatchResult& out) {
  PairBatch in;
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) in.corner[k][d][0] = corners[k][d];
  (vertex_triangle ? vertex_triangle_batch : edge_edge_batch)(in, 1, penalty, out);
}

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  PairBatchResult r;
  evaluate_one_pair(true, {p, a, b, c}, nullptr, r);
  return {-r.weight[1][0], -r.weight[2][0], -r.weight[3][0]};
}

Eigen::Vector2d closest_points_of_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                           const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  PairBatchResult r;
  evaluate_one_pair(false, {p0, p1, q0, q1}, nullptr, r);
  return {r.weight[1][0], -r.weight[3][0]};
}

namespace {

using Triangle = const Eigen::Vector3d*;

// Whether the projections of t and u on `axis` leave a gap between them.
bool separated_along(const Eigen::Vector3d& axis, Triangle t, Triangle u) {
  double t_lo = axis.dot(t[0]), t_hi = t_lo, u_lo = axis.dot(u[0]), u_hi = u_lo;
  for (int v = 1; v < 3; ++v) {
    t_lo = std::min(t_lo, axis.dot(t[v]));
    t_hi = std::max(t_hi, axis.dot(t[v]));
    u_lo = std::min(u_lo, axis.dot(u[v]));
    u_hi = std::max(u_hi, axis.dot(u[v]));
  }
  return t_hi < u_lo || u_hi < t_lo;
}

}  // namespace

bool triangles_intersect(const Eigen::Vector3d t[3], const Eigen::Vector3d u[3]) {
  // Two convex sets are apart iff some axis separates them; for triangles
  // the normals, the crosses of their edges and the in-plane normals of
  // their edges (for coplanar pairs) are enough. A degenerate axis
  // (parallel edges) separates nothing, so the others decide.
  Eigen::Vector3d te[3], ue[3];
  for (int v = 0; v < 3; ++v) {
    te[v] = t[(v + 1) % 3] - t[v];
    ue[v] = u[(v + 1) % 3] - u[v];
  }
  const Eigen::Vector3d tn = te[0].cross(te[1]), un = ue[0].cross(ue[1]);
  if (separated_along(tn, t, u) || separated_along(un, t, u)) return false;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      if (separated_along(te[i].cross(ue[j]), t, u)) return false;
    if (separated_along(tn.cross(te[i]), t, u) || separated_along(un.cross(ue[i]), t, u))
      return false;
  }
  return true;
}

}  // namespace sulci
