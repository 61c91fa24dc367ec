#include "sim/ramp_protocol.h"

#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "test_scenarios.h"

namespace sulci {
namespace {

TEST(RampProtocol, StepsLambdaInTheRequestedIncrementsAndRelaxesEach) {
  Simulation sim(testing::small_layer(8, 8, 4, 0.8, 0.0));
  RampSpec spec;
  spec.target_lambda_x = 0.7;
  spec.increment = 0.02;
  spec.strain_ratio = 0.5;
  spec.tolerance = 1e-6;
  spec.max_steps = 5000;
  RampProtocol ramp(spec, sim);
  for (int i = 0; i < 100000 && !ramp.done(); ++i) ramp.after_step(sim, sim.advance(1));
  ASSERT_TRUE(ramp.done());
  const auto& p = ramp.points();
  ASSERT_EQ(p.size(), 6u);  // 0.80, 0.78, ..., 0.70
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i].lambda_x, 0.8 - 0.02 * double(i), 1e-12);
    EXPECT_NEAR(p[i].lambda_y, 1.0 + 0.5 * (p[i].lambda_x - 1.0), 1e-12) << "strain ratio kept";
    EXPECT_NEAR(p[i].threshold_measure, p[i].lambda_x * std::sqrt(p[i].lambda_y), 1e-12);
    EXPECT_TRUE(p[i].relaxed);
    EXPECT_NEAR(p[i].energy_ratio, 1.0, 1e-6) << "a flat layer above the Biot point stays homogeneous";
  }
}

TEST(RampProtocol, RefusesNonsense) {
  Simulation sim(testing::small_layer(8, 8, 3, 0.8, 0.0));
  RampSpec bad;
  bad.increment = 0;
  EXPECT_THROW(RampProtocol(bad, sim), std::invalid_argument);
  bad = RampSpec{};
  bad.target_lambda_x = -1;
  EXPECT_THROW(RampProtocol(bad, sim), std::invalid_argument);
  bad = RampSpec{};
  bad.strain_ratio = 2;
  EXPECT_THROW(RampProtocol(bad, sim), std::invalid_argument);
}

}  // namespace
}  // namespace sulci
