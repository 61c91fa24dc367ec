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

using Real = long double;
using V3 = Eigen::Matrix<Real, 3, 1>;

// Sign of the volume of (a, b, c, d): positive when d lies above the plane
// of a, b, c seen counter-clockwise.
int orient(const V3& a, const V3& b, const V3& c, const V3& d) {
  const Real v = (b - a).cross(c - a).dot(d - a);
  return (v > 0) - (v < 0);
}

// Whether segment p-q meets triangle t (including its boundary).
bool segment_meets_triangle(const V3& p, const V3& q, const V3 t[3]) {
  const int sp = orient(t[0], t[1], t[2], p), sq = orient(t[0], t[1], t[2], q);
  if (sp == sq && sp != 0) return false;
  if (sp == 0 && sq == 0) return false;  // coplanar: covered by the other edges' tests
  // The line p-q passes through the triangle iff it sees its edges with one sense.
  const int s0 = orient(p, q, t[0], t[1]), s1 = orient(p, q, t[1], t[2]),
            s2 = orient(p, q, t[2], t[0]);
  const bool neg = s0 < 0 || s1 < 0 || s2<0, pos = s0> 0 || s1 > 0 || s2 > 0;
  return !(neg && pos);
}

}  // namespace

bool triangles_intersect(const Eigen::Vector3d t_in[3], const Eigen::Vector3d u_in[3]) {
  V3 t[3], u[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = t_in[i].cast<Real>();
    u[i] = u_in[i].cast<Real>();
  }
  // Two triangles in general position intersect iff an edge of one pierces the other.
  for (int i = 0; i < 3; ++i) {
    if (segment_meets_triangle(t[i], t[(i + 1) % 3], u)) return true;
    if (segment_meets_triangle(u[i], u[(i + 1) % 3], t)) return true;
  }
  return false;
}

}  // namespace sulci
