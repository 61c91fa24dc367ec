#pragma once
/// @file contact_pair_batch.h
/// Closest points and contact penalties of many surface pairs at once:
/// vertex-triangle and edge-edge pairs in batches whose corners are stored
/// as structure of arrays, evaluated without branches so that the compiler
/// puts the pairs of a batch into vector lanes. Every closest-point and
/// contact evaluation of the program goes through these two functions.
/// Plain arrays only (no Eigen): the file may be built for a wider
/// instruction set than the rest of the program.

namespace sulci {

/// Pairs per batch.
inline constexpr int kPairBatch = 64;

/// The four corners of up to kPairBatch pairs: corner[k][axis][pair]. For a
/// vertex-triangle pair the corners are the vertex p and the triangle a, b,
/// c; for an edge-edge pair p0, p1 and q0, q1.
struct PairBatch {
  double corner[4][3][kPairBatch];
};

/// What a batch evaluation gives per pair.
struct PairBatchResult {
  double distance[kPairBatch];
  /// Weights of the corners in the separation vector, first feature minus
  /// second: diff = sum_k weight[k] corner[k] (vertex-triangle: 1, -w_a,
  /// -w_b, -w_c with the closest point's barycentric weights; edge-edge:
  /// 1 - s, s, -(1 - t), -t).
  double weight[4][kPairBatch];
  /// The penalty K a^3 ((d_c - d)/d_c)^2 (0 at and past the range; for an
  /// edge-edge pair times the parallel weight m) and its forces on the
  /// corners, exactly -dE/dx (filled only when asked for).
  double energy[kPairBatch];
  double force[4][3][kPairBatch];
};

/// Below this sin^2 of the angle between two edges their pair's penalty is
/// scaled down smoothly to 0 at parallel (see parallel_weight()).
inline constexpr double kParallelSin2 = 1e-3;

/// The weight m of an edge-edge pair's penalty given sin^2 of the edges'
/// angle: u (2 - u) with u = sin^2 / kParallelSin2 below 1, else 1. It
/// vanishes on parallel edges, whose distance has a kink, with a zero
/// gradient there (sin^2 is quadratic in the angle), so the pair's energy is
/// differentiable. Sets dm/dsin^2 and d2m/d(sin^2)^2 (selects only: it runs
/// in the batches' lanes).
inline double parallel_weight(double sin2, double* dm, double* d2m) {
  const double u = sin2 / kParallelSin2;
  const bool soft = u < 1.0;
  *dm = soft ? 2.0 * (1.0 - u) / kParallelSin2 : 0.0;
  *d2m = soft ? -2.0 / (kParallelSin2 * kParallelSin2) : 0.0;
  return soft ? u * (2.0 - u) : 1.0;
}

/// The contact penalty's stiffness K a^3 and range d_c.
struct PenaltyParams {
  double stiffness;
  double range;
};

/// The penalty K a^3 ((d_c - d)/d_c)^2 for d < d_c, else 0, and its slope
/// `magnitude` = -dE/dd >= 0 (selects only: it runs in the batches' lanes).
inline double penalty_at(double d, const PenaltyParams& p, double* magnitude) {
  const double reach = (p.range - d) / p.range;
  const double g = d < p.range ? reach : 0.0;
  *magnitude = 2.0 * p.stiffness * g / p.range;
  return p.stiffness * g * g;
}

/// Evaluate pairs 0 .. n-1 (n <= kPairBatch) of `in`: distances and weights
/// always, energies and forces when `penalty` is non-null.
void vertex_triangle_batch(const PairBatch& in, int n, const PenaltyParams* penalty,
                           PairBatchResult& out);
void edge_edge_batch(const PairBatch& in, int n, const PenaltyParams* penalty,
                     PairBatchResult& out);

}  // namespace sulci
