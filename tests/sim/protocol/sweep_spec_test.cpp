#include "sim/protocol/sweep_spec.h"

#include <gtest/gtest.h>

namespace sulci {
namespace {

TEST(SweepSpec, CartesianProductWithTiedKeysAndTheLastKeyFastest) {
  const SweepPlan p = expand_sweep(R"({"set": {"mesh.nx": 8, "mesh.ny": 8, "run.steps": 10},
      "vary": {"material.K": [2, 30], "load.lambda_x,load.lambda_y": [0.54, 0.6, 0.7]}})",
                                   "spec", ".");
  ASSERT_EQ(p.jobs.size(), 6u);
  ASSERT_EQ(p.varied.size(), 2u);
  EXPECT_EQ(p.varied[0], "material.K");
  EXPECT_EQ(p.jobs[0].name, "job_0001");
  EXPECT_EQ(p.jobs[5].name, "job_0006");
  const double K[] = {2, 2, 2, 30, 30, 30}, L[] = {0.54, 0.6, 0.7, 0.54, 0.6, 0.7};
  for (std::size_t j = 0; j < 6; ++j) {
    const Scenario& s = p.jobs[j].scenario;
    EXPECT_EQ(s.material.K, K[j]);
    EXPECT_EQ(s.load.lambda_x, L[j]);
    EXPECT_EQ(s.load.lambda_y, L[j]) << "tied keys take the same value";
    EXPECT_EQ(s.mesh.nx, 8);
    EXPECT_EQ(s.run.steps, 10);
  }
  EXPECT_EQ(p.jobs[4].values[1], "0.6");
}

TEST(SweepSpec, BadSpecsAreRefusedNamingWhatIsWrong) {
  auto message = [](const std::string& text) {
    try {
      expand_sweep(text, "spec.json", ".");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(R"({"vary": {"material.Q": [1]}})").find("material.Q"), std::string::npos);
  EXPECT_NE(message(R"({"vary": {"material.K": [-1]}})").find("material.K = -1"),
            std::string::npos);
  EXPECT_NE(message(R"({"vary": {"material.K": []}})").find("non-empty"), std::string::npos);
  EXPECT_NE(message(R"({"vary": {}})").find("vary"), std::string::npos);
  EXPECT_NE(message(R"({"vry": {}})").find("unknown entry \"vry\""), std::string::npos);
  EXPECT_NE(
      message(R"({"base": "no/such.json", "vary": {"material.K": [2]}})").find("no/such.json"),
      std::string::npos);
  EXPECT_NE(message("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(
      message(
          R"({"vary": {"run.steps": [1,2,3,4,5,6,7,8,9,10], "output.every": [1,2,3,4,5,6,7,8,9,10],
      "material.K": [1,2,3,4,5,6,7,8,9,10], "material.mu": [1,2,3,4,5,6,7,8,9,10],
      "perturbation.seed": [1,2,3,4,5,6,7,8,9,10,11]}})")
          .find("more than 100000"),
      std::string::npos);
}

}  // namespace
}  // namespace sulci
