#include "sim/elastic/elastic_hessian_product.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/analysis/flat_stability.h"
#include "sim/core/random.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

// The matrix-free product against the assembled exact Hessian, free rows
// only (the base is clamped), on a roughened compressed layer.
void expect_matches_assembled(Scenario s) {
  Simulation sim(s);
  const std::vector<double>& x = sim.state().x;
  const BlockSparseMatrix H = elastic_hessian(sim);
  SplitMix64 rng(17);
  const std::size_t free0 = 3 * std::size_t(sim.mesh().first_free_node());
  std::vector<double> v(x.size(), 0.0);
  for (std::size_t i = free0; i < v.size(); ++i) v[i] = rng.symmetric();
  std::vector<double> assembled(x.size() - free0), free_product(x.size(), 0.0);
  H.multiply(v.data() + free0, assembled.data());
  ElasticHessianProduct(sim.mesh())
      .add(sim.grown_shapes(), sim.material(), x.data(), v.data(), free_product.data());
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < assembled.size(); ++i) {
    worst = std::max(worst, std::abs(assembled[i] - free_product[free0 + i]));
    scale = std::max(scale, std::abs(assembled[i]));
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-12 * scale);
}

TEST(ElasticHessianProduct, MatchesTheAssembledHessianOnTheRectangularMesh) {
  expect_matches_assembled(testing::small_layer(10, 8, 6, 0.54, 0.2));
}

TEST(ElasticHessianProduct, MatchesTheAssembledHessianOnTheHexagonalMesh) {
  Scenario s = testing::small_layer(9, 8, 6, 0.54, 0.2);
  s.mesh.kind = MeshKind::kHex;
  expect_matches_assembled(s);
}

TEST(ElasticHessianProduct, OneAndTwoThreadsGiveTheSameBits) {
  Simulation sim(testing::small_layer(16, 16, 7, 0.54, 0.2));
  const std::vector<double>& x = sim.state().x;
  std::vector<double> v(x.size());
  SplitMix64 rng(5);
  for (double& e : v) e = rng.symmetric();
  std::vector<double> one(x.size(), 0.0), two(x.size(), 0.0);
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  ElasticHessianProduct(sim.mesh())
      .add(sim.grown_shapes(), sim.material(), x.data(), v.data(), one.data());
  omp_set_num_threads(2);
  ElasticHessianProduct(sim.mesh())
      .add(sim.grown_shapes(), sim.material(), x.data(), v.data(), two.data());
  omp_set_num_threads(before);
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace sulci
