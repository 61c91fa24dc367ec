#include "sim/contact/contact_hessian.h"

#include <Eigen/Dense>
#include <cmath>

#include "sim/contact/surface_geometry.h"
#include "sim/core/psd_projection.h"

namespace sulci {

namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

// The closest-point parameters that are free at this pair's minimum, each as
// the change of the four corner weights it makes (weights of r = sum w_k x_k).
struct FreeDirections {
  int count = 0;
  Eigen::Vector4d c[2];
};

FreeDirections free_directions(bool vertex_triangle, const double (&w)[4]) {
  FreeDirections f;
  auto add = [&](int from, int to) {
    // Weight moves from corner `from` to corner `to` of the same feature.
    Eigen::Vector4d c = Eigen::Vector4d::Zero();
    c[from] = 1.0;
    c[to] = -1.0;
    f.c[f.count++] = c;
  };
  if (vertex_triangle) {
    // Corners 1..3 carry -w_a, -w_b, -w_c: the nonzero ones span the
    // closest feature (face, edge or vertex) and its free directions.
    int on[3], n = 0;
    for (int k = 1; k < 4; ++k)
      if (w[k] != 0.0) on[n++] = k;
    for (int k = 1; k < n; ++k) add(on[0], on[k]);
  } else {
    if (w[0] != 0.0 && w[1] != 0.0) add(0, 1);
    if (w[2] != 0.0 && w[3] != 0.0) add(2, 3);
  }
  return f;
}

// sin^2 of the angle between edges d1 = x1 - x0 and d2 = x3 - x2, with its
// gradient and Hessian over the four corners (sin^2 = 1 - b^2 / (a e), a =
// |d1|^2, e = |d2|^2, b = d1 . d2). False for a collapsed edge.
bool edge_angle(const Eigen::Vector3d (&x)[4], double* sin2, Vec12* grad, Mat12* hess) {
  using M3 = Eigen::Matrix3d;
  const Eigen::Vector3d d1 = x[1] - x[0], d2 = x[3] - x[2];
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2);
  if (!(a > 0.0 && e > 0.0)) return false;
  *sin2 = d1.cross(d2).squaredNorm() / (a * e);
  if (!grad) return true;
  // g = b^2 / (a e) = 1 - sin^2: dg/dd1 = u v1, dg/dd2 = u v2.
  const double u = 2.0 * b / (a * e);
  const Eigen::Vector3d v1 = d2 - (b / a) * d1, v2 = d1 - (b / e) * d2;
  const Eigen::Vector3d u1 = 2.0 / (a * e) * (d2 - 2.0 * (b / a) * d1),
                        u2 = 2.0 / (a * e) * (d1 - 2.0 * (b / e) * d2);
  const M3 id = M3::Identity();
  Eigen::Matrix<double, 6, 6> hg;
  hg.block<3, 3>(0, 0) = v1 * u1.transpose() +
                         u * (-(b / a) * id - d1 * (d2 / a - 2.0 * b / (a * a) * d1).transpose());
  hg.block<3, 3>(0, 3) = v1 * u2.transpose() + u * (id - d1 * d1.transpose() / a);
  hg.block<3, 3>(3, 0) = v2 * u1.transpose() + u * (id - d2 * d2.transpose() / e);
  hg.block<3, 3>(3, 3) = v2 * u2.transpose() +
                         u * (-(b / e) * id - d2 * (d1 / e - 2.0 * b / (e * e) * d2).transpose());
  Eigen::Matrix<double, 6, 1> gg;
  for (int k = 0; k < 3; ++k) {  // (not a comma initialiser: GCC 12 misreads its bounds)
    gg[k] = u * v1[k];
    gg[3 + k] = u * v2[k];
  }
  // Corners: d1 = x1 - x0, d2 = x3 - x2.
  Eigen::Matrix<double, 12, 6> t = Eigen::Matrix<double, 12, 6>::Zero();
  t.block<3, 3>(0, 0) = -id;
  t.block<3, 3>(3, 0) = id;
  t.block<3, 3>(6, 3) = -id;
  t.block<3, 3>(9, 3) = id;
  *grad = -(t * gg);
  const Mat12 h = -(t * hg * t.transpose());
  *hess = 0.5 * (h + h.transpose());
  return true;
}

// An edge-edge pair's penalty P is weighted by m(sin^2) (contact_pair_batch.h):
// E = m P, grad E = m grad P + P m' grad s, and
// hess E = m hess P + m' (grad s grad P^T + grad P grad s^T) + P (m'' grad s grad s^T + m' hess s).
void weigh_parallel(const Eigen::Vector3d (&x)[4], PairHessian& out) {
  double sin2;
  Vec12 gs;
  Mat12 hs;
  if (!edge_angle(x, &sin2, &gs, &hs)) return;
  double dm, d2m;
  const double m = parallel_weight(sin2, &dm, &d2m);
  if (!(sin2 < kParallelSin2)) return;
  const double p = out.energy;
  const Vec12 gp = out.gradient;
  out.hessian = m * out.hessian + dm * (gs * gp.transpose() + gp * gs.transpose()) +
                p * (d2m * gs * gs.transpose() + dm * hs);
  out.gradient = m * gp + p * dm * gs;
  out.energy = m * p;
  out.gauss_newton *= m;
}

}  // namespace

PairHessian pair_hessian(bool vertex_triangle, const Eigen::Vector3d (&x)[4],
                         const ContactParams& params, bool project) {
  PairHessian out;
  PairBatchResult r;
  const PenaltyParams penalty{params.stiffness, params.range};
  evaluate_one_pair(vertex_triangle, x, &penalty, r);
  const double d = r.distance[0];
  out.distance = d;
  if (!(d < params.range) || !(d > 0.0)) return out;
  const double w[4] = {r.weight[0][0], r.weight[1][0], r.weight[2][0], r.weight[3][0]};
  Eigen::Vector3d diff = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) diff += w[k] * x[k];
  // f = |r|^2 / 2: f_x = w (x) r and f_xx = w w^T (x) I.
  Vec12 gf;
  Mat12 hf = Mat12::Zero();
  for (int k = 0; k < 4; ++k) {
    gf.segment<3>(3 * k) = w[k] * diff;
    for (int l = 0; l < 4; ++l) hf.block<3, 3>(3 * k, 3 * l).diagonal().setConstant(w[k] * w[l]);
  }
  // Free parameters: e_m = sum_k c_mk x_k, f_tt = e_m . e_n and
  // f_xt(k, m) = c_mk r + w_k e_m; eliminating them gives the exact Hessian.
  const FreeDirections free = free_directions(vertex_triangle, w);
  if (free.count > 0) {
    Eigen::Matrix<double, 12, 2> fxt = Eigen::Matrix<double, 12, 2>::Zero();
    Eigen::Matrix2d ftt = Eigen::Matrix2d::Identity();
    Eigen::Vector3d e[2];
    for (int m = 0; m < free.count; ++m) {
      e[m].setZero();
      for (int k = 0; k < 4; ++k) e[m] += free.c[m][k] * x[k];
    }
    for (int m = 0; m < free.count; ++m) {
      for (int n = 0; n < free.count; ++n) ftt(m, n) = e[m].dot(e[n]);
      for (int k = 0; k < 4; ++k) fxt.block<3, 1>(3 * k, m) = free.c[m][k] * diff + w[k] * e[m];
    }
    const int n = free.count;
    // A degenerate (parallel or collapsed) feature has no unique closest
    // point: its correction is left out rather than divided by zero.
    const double scale = ftt.topLeftCorner(n, n).diagonal().prod();
    const double det = ftt.topLeftCorner(n, n).determinant();
    if (det > 1e-12 * scale)
      hf -= fxt.leftCols(n) * ftt.topLeftCorner(n, n).inverse() * fxt.leftCols(n).transpose();
  }
  // E(d) with d = sqrt(2 f): grad d = f_x / d, hess d = (f_xx - grad d grad d^T) / d.
  double magnitude;
  out.energy = penalty_at(d, penalty, &magnitude);
  const double slope = -magnitude;                                                  // dE/dd
  const double curvature = 2.0 * params.stiffness / (params.range * params.range);  // d2E/dd2
  const Vec12 gd = gf / d;
  const Mat12 hd = (hf - gd * gd.transpose()) / d;
  out.gradient = slope * gd;
  out.gauss_newton = curvature * gd * gd.transpose();
  out.hessian = out.gauss_newton + slope * hd;
  out.hessian = 0.5 * (out.hessian + out.hessian.transpose());
  if (!vertex_triangle) weigh_parallel(x, out);
  if (project) out.hessian = project_psd<12>(out.hessian);
  return out;
}

Eigen::Matrix<double, 12, 12> pair_entering_block(bool vertex_triangle,
                                                  const Eigen::Vector3d (&x)[4],
                                                  const ContactParams& params) {
  PairBatchResult r;
  evaluate_one_pair(vertex_triangle, x, nullptr, r);
  const double d = r.distance[0];
  if (!(d > 0.0)) return Mat12::Zero();
  Eigen::Vector3d diff = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) diff += r.weight[k][0] * x[k];
  Vec12 gd;
  for (int k = 0; k < 4; ++k) gd.segment<3>(3 * k) = r.weight[k][0] * diff / d;
  const double curvature = 2.0 * params.stiffness / (params.range * params.range);
  double weight = 1.0, sin2, dm, d2m;
  if (!vertex_triangle && edge_angle(x, &sin2, nullptr, nullptr))
    weight = parallel_weight(sin2, &dm, &d2m);
  return weight * curvature * gd * gd.transpose();
}

}  // namespace sulci
