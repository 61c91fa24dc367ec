#include "sim/contact/contact_pair_batch.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "sim/contact/surface_geometry.h"
#include "sim/core/random.h"

namespace sulci {
namespace {

using Vec3 = Eigen::Vector3d;
const PenaltyParams kPenalty{30.0, 1.0 / 3.0};

Vec3 corner_of(const PairBatch& in, int k, int i) {
  return {in.corner[k][0][i], in.corner[k][1][i], in.corner[k][2][i]};
}

// A full batch of pairs about one unit apart, with hand-made awkward ones
// among them: exactly parallel and collinear edges, a vertex on a corner, a
// needle triangle.
PairBatch awkward_batch(std::uint64_t seed) {
  SplitMix64 rng(seed);
  PairBatch in;
  for (int i = 0; i < kPairBatch; ++i)
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d)
        in.corner[k][d][i] = (k == 0 ? 0.0 : 0.6 * k) + 0.7 * rng.symmetric();
  auto set = [&](int i, const Vec3(&v)[4]) {
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) in.corner[k][d][i] = v[k][d];
  };
  // Every third lane: the first corner just off an interior point of the
  // triangle of the other three (a vertex over a face's interior).
  for (int i = 0; i < kPairBatch; i += 3) {
    const double u = 0.1 + 0.3 * rng.uniform(), v = 0.1 + 0.3 * rng.uniform();
    for (int d = 0; d < 3; ++d)
      in.corner[0][d][i] = (1 - u - v) * in.corner[1][d][i] + u * in.corner[2][d][i] +
                           v * in.corner[3][d][i] + 0.1 * rng.symmetric();
  }
  set(3, {{0, 0, 0}, {1, 0, 0}, {0.2, 0.1, 0.1}, {1.2, 0.1, 0.1}});     // parallel edges
  set(7, {{0, 0, 0}, {1, 0, 0}, {1.1, 0, 0}, {2.0, 0, 0}});             // collinear edges
  set(11, {{1, 0, 0.2}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}});              // vertex over a corner
  set(13, {{0.5, 0.1, 0.2}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}});          // needle (flat) triangle
  set(17, {{0, 0, 0}, {1, 0, 0}, {0.2, 0.1, 0.1}, {1.2, 0.12, 0.11}});  // nearly parallel edges
  return in;
}

// The smallest distance between the two features of pair i, by sampling.
double sampled_distance(const PairBatch& in, int i, bool vertex_triangle) {
  const Vec3 v[4] = {corner_of(in, 0, i), corner_of(in, 1, i), corner_of(in, 2, i),
                     corner_of(in, 3, i)};
  double best = 1e300;
  const int n = 300;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const double u = double(a) / n, w = double(b) / n;
      if (vertex_triangle) {
        if (a + b > n) continue;
        best = std::min(best, (v[0] - ((1 - u - w) * v[1] + u * v[2] + w * v[3])).norm());
      } else {
        best = std::min(best, ((v[0] + u * (v[1] - v[0])) - (v[2] + w * (v[3] - v[2]))).norm());
      }
    }
  return best;
}

// Every lane of a full (vectorised) batch: its distance is the features'
// smallest distance, its weights give that separation, and it agrees with
// the same pair evaluated alone.
void check_batch(bool vertex_triangle) {
  auto kernel = vertex_triangle ? vertex_triangle_batch : edge_edge_batch;
  const PairBatch in = awkward_batch(vertex_triangle ? 21 : 22);
  PairBatchResult all;
  kernel(in, kPairBatch, &kPenalty, all);
  for (int i = 0; i < kPairBatch; ++i) {
    const double d = all.distance[i];
    ASSERT_TRUE(std::isfinite(d)) << "pair " << i;
    const double sampled = sampled_distance(in, i, vertex_triangle);
    EXPECT_LE(d, sampled + 1e-12) << "pair " << i;
    EXPECT_GT(d, sampled - 1e-2) << "pair " << i;
    Vec3 diff = Vec3::Zero();
    double weight_sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      diff += all.weight[k][i] * corner_of(in, k, i);
      weight_sum += all.weight[k][i];
    }
    EXPECT_NEAR(diff.norm(), d, 1e-12) << "pair " << i;
    EXPECT_NEAR(weight_sum, 0.0, 1e-12) << "pair " << i;
    // Alone in lane 0 (the loop's remainder path).
    const Vec3 corners[4] = {corner_of(in, 0, i), corner_of(in, 1, i), corner_of(in, 2, i),
                             corner_of(in, 3, i)};
    PairBatchResult single;
    evaluate_one_pair(vertex_triangle, corners, &kPenalty, single);
    EXPECT_NEAR(single.distance[0], d, 1e-13 * (1.0 + d)) << "pair " << i;
    EXPECT_NEAR(single.energy[0], all.energy[i], 1e-12) << "pair " << i;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(single.force[k][c][0], all.force[k][c][i], 1e-10) << "pair " << i;
  }
}

TEST(PairLanes, VertexTriangleBatchFindsTheClosestPointInEveryLane) {
  check_batch(true);
}

TEST(PairLanes, EdgeEdgeBatchFindsTheClosestPointsInEveryLane) {
  check_batch(false);
}

// Energies and forces of a batch: the penalty of each lane's distance, no
// net force, and forces only in range.
TEST(PairLanes, PenaltyOfEachLaneFollowsItsDistance) {
  const PairBatch in = awkward_batch(5);
  for (const bool vertex_triangle : {true, false}) {
    PairBatchResult r;
    (vertex_triangle ? vertex_triangle_batch : edge_edge_batch)(in, kPairBatch, &kPenalty, r);
    int in_range = 0, parallel = 0, soft = 0;
    for (int i = 0; i < kPairBatch; ++i) {
      const double d = r.distance[i];
      const double g = std::max(0.0, (kPenalty.range - d) / kPenalty.range);
      // Edge-edge pairs: times the parallel weight of the edges' angle.
      double weight = 1.0, dm, d2m;
      if (!vertex_triangle) {
        const Vec3 d1 = corner_of(in, 1, i) - corner_of(in, 0, i),
                   d2 = corner_of(in, 3, i) - corner_of(in, 2, i);
        const double lengths = d1.squaredNorm() * d2.squaredNorm();  // 0: a collapsed edge
        if (lengths > 0.0)
          weight = parallel_weight(d1.cross(d2).squaredNorm() / lengths, &dm, &d2m);
        parallel += weight < 1.0;
        soft += weight > 0.0 && weight < 1.0 && d < kPenalty.range;
      }
      EXPECT_NEAR(r.energy[i], weight * kPenalty.stiffness * g * g, 1e-12);
      Vec3 net = Vec3::Zero();
      double largest = 0.0;
      for (int k = 0; k < 4; ++k) {
        const Vec3 f(r.force[k][0][i], r.force[k][1][i], r.force[k][2][i]);
        net += f;
        largest = std::max(largest, f.norm());
      }
      EXPECT_LT(net.norm(), 1e-12);
      if (d < kPenalty.range) {
        ++in_range;
        if (weight > 0.0) {
          EXPECT_GT(largest, 0.0) << "a pair in range pushes its corners apart";
        }
      } else {
        EXPECT_EQ(largest, 0.0);
      }
    }
    EXPECT_GT(in_range, 3) << "the batch must hold pairs in range";
    if (!vertex_triangle) {
      EXPECT_GT(parallel, 0) << "and parallel edges";
      EXPECT_GT(soft, 0) << "and edges in range partly weighted";
    }
  }
}

}  // namespace
}  // namespace sulci
