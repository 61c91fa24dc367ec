#include "sim/surface_geometry.h"

#include <Eigen/Dense>
#include <algorithm>

namespace sulci {

namespace {

// Parameter of the closest point to p on segment a + s (b - a).
double segment_parameter(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

}  // namespace

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Inside the prism over the triangle the projection onto its plane is the
  // answer; otherwise the closest point lies on the nearest edge.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac);
  const double det = d00 * d11 - d01 * d01;
  if (det > 1e-14 * d00 * d11) {
    const double r0 = ap.dot(ab), r1 = ap.dot(ac);
    const double v = (d11 * r0 - d01 * r1) / det, w = (d00 * r1 - d01 * r0) / det;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) return {1.0 - v - w, v, w};
  }
  const Eigen::Vector3d* corner[3] = {&a, &b, &c};
  Eigen::Vector3d best(1.0, 0.0, 0.0);
  double best_d2 = (p - a).squaredNorm();
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;
    const double s = segment_parameter(p, *corner[i], *corner[j]);
    const double d2 = (p - ((1.0 - s) * *corner[i] + s * *corner[j])).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.setZero();
      best[i] = 1.0 - s;
      best[j] = s;
    }
  }
  return best;
}

Eigen::Vector2d closest_points_of_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                           const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Minimise |p0 + s d1 - q0 - t d2|^2 over the unit square: the best of
  // the free minimum (when it lies inside) and the exact minima along the
  // square's four edges. Keeping all five makes the distance continuous even
  // for nearly parallel segments, where the free minimum is ill-conditioned.
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  auto dist2 = [&](const Eigen::Vector2d& st) { return (r + st[0] * d1 - st[1] * d2).squaredNorm(); };
  Eigen::Vector2d cand[5] = {{0.0, segment_parameter(p0, q0, q1)},
                             {1.0, segment_parameter(p1, q0, q1)},
                             {segment_parameter(q0, p0, p1), 0.0},
                             {segment_parameter(q1, p0, p1), 1.0},
                             {-1.0, -1.0}};
  const double a = d1.dot(d1), e = d2.dot(d2), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
  const double det = a * e - b * b;
  if (det > 0.0) {
    const double s = (b * f - c * e) / det, t = (a * f - b * c) / det;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) cand[4] = {s, t};
  }
  Eigen::Vector2d best = cand[0];
  double best_d2 = dist2(best);
  for (int k = 1; k < 5; ++k) {
    if (cand[k][0] < 0.0) continue;
    const double d2v = dist2(cand[k]);
    if (d2v < best_d2) {
      best_d2 = d2v;
      best = cand[k];
    }
  }
  return best;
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
  const int s0 = orient(p, q, t[0], t[1]), s1 = orient(p, q, t[1], t[2]), s2 = orient(p, q, t[2], t[0]);
  const bool neg = s0 < 0 || s1 < 0 || s2 < 0, pos = s0 > 0 || s1 > 0 || s2 > 0;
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
