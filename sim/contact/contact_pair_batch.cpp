// Contact pairs in vector lanes: every branch of the closest-point search is
// evaluated and the answer picked by selects, so a batch's loop vectorises.
#include "sim/contact/contact_pair_batch.h"

#include <algorithm>
#include <cmath>

// Batches never overlap their results: the loops over a batch's pairs carry
// no dependence. GCC is told so (it would otherwise give up on the many
// run-time alias checks); other compilers (clang in the fuzzing build) are
// left to their own judgement, where a forced request that fails would warn.
#if defined(__GNUC__) && !defined(__clang__)
#define SULCI_INDEPENDENT_LOOP _Pragma("GCC ivdep")
#else
#define SULCI_INDEPENDENT_LOOP
#endif

namespace sulci {

namespace {

struct V {
  double x, y, z;
};
inline V sub(V a, V b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline double dot(V a, V b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V axpy(double s, V d, V a) {
  return {a.x + s * d.x, a.y + s * d.y, a.z + s * d.z};
}
// num / den clamped to [0, 1]; 0 where den <= 0 (a degenerate segment).
// Selects only (no branches), so that the loops around it vectorise.
inline double ratio01(double num, double den) {
  const bool ok = den > 0.0;
  const double q = num / (ok ? den : 1.0);
  const double clamped = q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
  return ok ? clamped : 0.0;
}
inline V corner(const PairBatch* __restrict in, int k, int i) {
  return {in->corner[k][0][i], in->corner[k][1][i], in->corner[k][2][i]};
}

// Distance from the separation vector, and with `penalty` the energy and
// forces: -dE/dx_k = magnitude weight_k diff / d (envelope theorem: the
// closest points' weights carry the gradient).
template <bool kPenalty>
inline void finish(const V& diff, const double w[4], int i, const PenaltyParams& penalty,
                   PairBatchResult* __restrict out) {
  const double d = std::sqrt(dot(diff, diff));
  out->distance[i] = d;
  for (int k = 0; k < 4; ++k) out->weight[k][i] = w[k];
  if constexpr (!kPenalty) return;
  double magnitude;
  out->energy[i] = penalty_at(d, penalty, &magnitude);
  const double inv_d = 1.0 / (d > 0.0 ? d : 1.0);
  const double inv = d > 0.0 ? inv_d : 0.0;
  const V n{diff.x * inv, diff.y * inv, diff.z * inv};
  for (int k = 0; k < 4; ++k) {
    const double s = magnitude * w[k];
    out->force[k][0][i] = s * n.x;
    out->force[k][1][i] = s * n.y;
    out->force[k][2][i] = s * n.z;
  }
}

// Parallel edges have no unique closest points and their distance has a
// kink there, on which a minimum of the energy can sit with a force that
// never vanishes (Newton stalled on one). So an edge-edge penalty P is
// weighted by parallel_weight(sin^2); the vertex-triangle pairs of the same
// edges keep the surfaces apart. Forces: m f_P - P m' grad sin^2.
inline void mollify_parallel(const V& d1, const V& d2, double a, double e, double b, int i,
                             PairBatchResult* __restrict out) {
  const V cr{d1.y * d2.z - d1.z * d2.y, d1.z * d2.x - d1.x * d2.z, d1.x * d2.y - d1.y * d2.x};
  const bool sized = (a > 0.0) & (e > 0.0);
  const double inv_a = 1.0 / (sized ? a : 1.0), inv_e = 1.0 / (sized ? e : 1.0);
  const double sin2 = sized ? dot(cr, cr) * inv_a * inv_e : 1.0;
  double dm, d2m;
  const double m = parallel_weight(sin2, &dm, &d2m);
  // grad sin^2: d/dd1 = c (b d1 / a - d2), d/dd2 = c (b d2 / e - d1), c = 2 b / (a e).
  // (At d = 0 the pair has no direction and no force: nor does its weight.)
  const double k = out->distance[i] > 0.0 ? out->energy[i] * dm * 2.0 * b * inv_a * inv_e : 0.0;
  const V g1 = axpy(-1.0, d2, V{b * inv_a * d1.x, b * inv_a * d1.y, b * inv_a * d1.z});
  const V g2 = axpy(-1.0, d1, V{b * inv_e * d2.x, b * inv_e * d2.y, b * inv_e * d2.z});
  const double g[2][3] = {{g1.x, g1.y, g1.z}, {g2.x, g2.y, g2.z}};
  for (int c = 0; c < 3; ++c) {
    out->force[0][c][i] = m * out->force[0][c][i] + k * g[0][c];
    out->force[1][c][i] = m * out->force[1][c][i] - k * g[0][c];
    out->force[2][c][i] = m * out->force[2][c][i] + k * g[1][c];
    out->force[3][c][i] = m * out->force[3][c][i] - k * g[1][c];
  }
  out->energy[i] *= m;
}

template <bool kPenalty>
void vertex_triangle_lanes(const PairBatch* __restrict in, int n, const PenaltyParams penalty,
                           PairBatchResult* __restrict out) {
  SULCI_INDEPENDENT_LOOP
  for (int i = 0; i < n; ++i) {
    const V p = corner(in, 0, i), a = corner(in, 1, i), b = corner(in, 2, i), c = corner(in, 3, i);
    // Inside the prism over the triangle the projection onto its plane is
    // the answer; otherwise the closest point lies on the nearest edge.
    const V ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d00 = dot(ab, ab), d01 = dot(ab, ac), d11 = dot(ac, ac);
    const double det = d00 * d11 - d01 * d01;
    const bool solvable = det > 1e-14 * d00 * d11;
    const double r0 = dot(ap, ab), r1 = dot(ap, ac), den = solvable ? det : 1.0;
    const double v = (d11 * r0 - d01 * r1) / den, w = (d00 * r1 - d01 * r0) / den;
    const bool inside = solvable & (v >= 0.0) & (w >= 0.0) & (v + w <= 1.0);
    // The three edges a-b, b-c, c-a; the first nearest one wins.
    const V bc = sub(c, b), bp = sub(p, b), ca = sub(a, c), cp = sub(p, c);
    const double s_ab = ratio01(r0, d00), s_bc = ratio01(dot(bp, bc), dot(bc, bc)),
                 s_ca = ratio01(dot(cp, ca), dot(ca, ca));
    const V e_ab = axpy(-s_ab, ab, ap), e_bc = axpy(-s_bc, bc, bp), e_ca = axpy(-s_ca, ca, cp);
    const double q_ab = dot(e_ab, e_ab), q_bc = dot(e_bc, e_bc), q_ca = dot(e_ca, e_ca);
    double wa = 1.0 - s_ab, wb = s_ab, wc = 0.0, best = q_ab;
    if (q_bc < best) {
      wa = 0.0;
      wb = 1.0 - s_bc;
      wc = s_bc;
      best = q_bc;
    }
    if (q_ca < best) {
      wa = s_ca;
      wb = 0.0;
      wc = 1.0 - s_ca;
    }
    if (inside) {
      wa = 1.0 - v - w;
      wb = v;
      wc = w;
    }
    const V diff{p.x - (wa * a.x + wb * b.x + wc * c.x), p.y - (wa * a.y + wb * b.y + wc * c.y),
                 p.z - (wa * a.z + wb * b.z + wc * c.z)};
    const double weights[4] = {1.0, -wa, -wb, -wc};
    finish<kPenalty>(diff, weights, i, penalty, out);
  }
}

template <bool kPenalty>
void edge_edge_lanes(const PairBatch* __restrict in, int n, const PenaltyParams penalty,
                     PairBatchResult* __restrict out) {
  SULCI_INDEPENDENT_LOOP
  for (int i = 0; i < n; ++i) {
    const V p0 = corner(in, 0, i), p1 = corner(in, 1, i), q0 = corner(in, 2, i),
            q1 = corner(in, 3, i);
    // Minimise |p0 + s d1 - q0 - t d2|^2 over the unit square: the best of
    // the free minimum (when it lies inside) and the exact minima along the
    // square's four edges. Keeping all five makes the distance continuous
    // even for nearly parallel segments, where the free minimum is
    // ill-conditioned.
    const V d1 = sub(p1, p0), d2 = sub(q1, q0), r = sub(p0, q0);
    const double a = dot(d1, d1), e = dot(d2, d2), b = dot(d1, d2), c = dot(d1, r), f = dot(d2, r);
    const double t0 = ratio01(f, e), t1 = ratio01(dot(sub(p1, q0), d2), e);
    const double s2 = ratio01(-c, a), s3 = ratio01(dot(sub(q1, p0), d1), a);
    const double det = a * e - b * b, den = det > 0.0 ? det : 1.0;
    const double sf = (b * f - c * e) / den, tf = (a * f - b * c) / den;
    const bool free_inside = (det > 0.0) & (sf >= 0.0) & (sf <= 1.0) & (tf >= 0.0) & (tf <= 1.0);
    auto dist2 = [&](double s, double t) {
      const V g = axpy(-t, d2, axpy(s, d1, r));
      return dot(g, g);
    };
    double s = 0.0, t = t0, best = dist2(0.0, t0);
    const double q1v = dist2(1.0, t1), q2v = dist2(s2, 0.0), q3v = dist2(s3, 1.0),
                 q4v = dist2(sf, tf);
    if (q1v < best) {
      s = 1.0;
      t = t1;
      best = q1v;
    }
    if (q2v < best) {
      s = s2;
      t = 0.0;
      best = q2v;
    }
    if (q3v < best) {
      s = s3;
      t = 1.0;
      best = q3v;
    }
    if (free_inside & (q4v < best)) {
      s = sf;
      t = tf;
    }
    const V diff = sub(axpy(s, d1, p0), axpy(t, d2, q0));
    const double weights[4] = {1.0 - s, s, -(1.0 - t), -t};
    finish<kPenalty>(diff, weights, i, penalty, out);
    if constexpr (kPenalty) mollify_parallel(d1, d2, a, e, b, i, out);
  }
}

}  // namespace

void vertex_triangle_batch(const PairBatch& in, int n, const PenaltyParams* penalty,
                           PairBatchResult& out) {
  if (penalty)
    vertex_triangle_lanes<true>(&in, n, *penalty, &out);
  else
    vertex_triangle_lanes<false>(&in, n, PenaltyParams{}, &out);
}

void edge_edge_batch(const PairBatch& in, int n, const PenaltyParams* penalty,
                     PairBatchResult& out) {
  if (penalty)
    edge_edge_lanes<true>(&in, n, *penalty, &out);
  else
    edge_edge_lanes<false>(&in, n, PenaltyParams{}, &out);
}

}  // namespace sulci
