#include "sim/scenario/scenario.h"

#include <gtest/gtest.h>

#include "sim/dynamics/simulation.h"
#include "sim/scenario/physical_units.h"

namespace sulci {
namespace {

// The error for `json`, which must name every one of `words`.
void expect_error(const std::string& json, std::initializer_list<const char*> words) {
  try {
    parse_scenario(json, "bad.json");
    ADD_FAILURE() << "accepted: " << json;
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    for (const char* w : words)
      EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' missing in: " << msg;
  }
}

TEST(Scenario, DefaultsAreThePapersFigure1Start) {
  const Scenario s = parse_scenario("{}", "empty");
  EXPECT_EQ(s.load.lambda_x, 0.54);
  EXPECT_EQ(s.load.lambda_y, 0.54);
  EXPECT_EQ(s.material.K, 30.0);
  EXPECT_EQ(s.material.mu, 1.0);
  EXPECT_EQ(s.dynamics.dt_factor, 1.0);
  EXPECT_EQ(s.dynamics.gamma, 1.0);
  EXPECT_EQ(s.perturbation.amplitude, 1e-3);
  EXPECT_EQ(s.mesh.nx / (s.mesh.nz - 1), 8);
}

TEST(Scenario, KeysAreReadFromTheirSections) {
  const Scenario s = parse_scenario(
      R"({"mesh": {"nx": 10, "ny": 12, "nz": 4, "a": 0.5}, "material": {"K": 2, "eta": 0.1},
          "load": {"lambda_x": 0.6, "lambda_y": 0.7}, "dynamics": {"dt_factor": 0.5, "gamma": 2},
          "perturbation": {"amplitude": 0.01, "seed": 9}, "run": {"steps": 10, "tolerance": 1e-6},
          "output": {"every": 5}})",
      "ok.json");
  EXPECT_EQ(s.mesh.nx, 10);
  EXPECT_EQ(s.mesh.ny, 12);
  EXPECT_EQ(s.mesh.a, 0.5);
  EXPECT_EQ(s.material.K, 2.0);
  EXPECT_EQ(s.load.lambda_y, 0.7);
  EXPECT_EQ(s.dynamics.dt_factor, 0.5);
  EXPECT_EQ(s.perturbation.seed, 9);
  EXPECT_EQ(s.run.tolerance, 1e-6);
  EXPECT_EQ(s.output.every, 5);
}

TEST(Scenario, EachInvalidValueNamesKeyValueAndRange) {
  expect_error(R"({"load": {"lambda_x": 0}})", {"load.lambda_x", "= 0", "[0.1, 4]"});
  expect_error(R"({"load": {"lambda_y": -0.5}})", {"load.lambda_y", "-0.5", "[0.1, 4]"});
  expect_error(R"({"material": {"K": 0}})", {"material.K", "= 0", "(0,"});
  expect_error(R"({"material": {"K": -3}})", {"material.K", "-3"});
  expect_error(R"({"material": {"mu": "soft"}})", {"material.mu", "not a number"});
  expect_error(R"({"mesh": {"nx": 7}})", {"mesh.nx", "7", "even"});
  expect_error(R"({"mesh": {"ny": 2}})", {"mesh.ny", "[4, 4096]"});
  expect_error(R"({"mesh": {"nz": 1}})", {"mesh.nz", "[2, 1024]"});
  expect_error(R"({"mesh": {"nx": 9.5}})", {"mesh.nx", "not an integer"});
  expect_error(R"({"mesh": {"kind": "triangle"}})", {"mesh.kind", "\"rect\""});
  expect_error(R"({"dynamics": {"dt_factor": 20}})", {"dynamics.dt_factor", "20", "(0, 10]"});
  expect_error(R"({"perturbation": {"amplitude": -1}})", {"perturbation.amplitude", "[0, 1]"});
  expect_error(R"({"run": {"steps": -5}})", {"run.steps", "-5"});
  expect_error(R"({"output": {"every": 0}})", {"output.every", "[1,"});
  expect_error(R"({"mesh": {"nx": 4000, "ny": 4000, "nz": 100}})", {"nodes", "2e8"});
}

TEST(Scenario, UnknownKeysSectionsAndBadJsonAreRefused) {
  expect_error(R"({"mesh": {"nq": 4}})", {"unknown key", "mesh.nq", "mesh.nx"});
  expect_error(R"({"meshes": {}})", {"unknown section", "meshes"});
  expect_error(R"({"mesh": 4})", {"mesh", "object"});
  expect_error(R"({"mesh": {"nx": 4)", {"bad.json", "not valid JSON"});
  expect_error(R"([1, 2])", {"top level"});
  // Found by the scenario fuzzer: a number beyond double range.
  expect_error(R"({"run": {"steps": 1e55555555555555535}})",
               {"bad.json", "not valid JSON", "overflow"});
}

TEST(Scenario, OverridesParseValidateAndRefuseNaN) {
  Scenario s;
  apply_override(s, "load.lambda_x=0.61");
  apply_override(s, "mesh.nx=32");
  EXPECT_EQ(s.load.lambda_x, 0.61);
  EXPECT_EQ(s.mesh.nx, 32);
  auto refused = [&](const std::string& a, const char* word) {
    try {
      apply_override(s, a);
      ADD_FAILURE() << "accepted " << a;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  refused("load.lambda_x=nan", "load.lambda_x");
  refused("material.K=-1", "material.K");
  refused("material.K=1e999", "material.K");
  refused("mesh.nx=31", "even");
  refused("load.lambda=0.5", "unknown key");
  refused("lambda_x", "section.key=value");
  EXPECT_EQ(s.load.lambda_x, 0.61) << "a refused override must not change the scenario";
}

TEST(Scenario, JsonRoundTripKeepsEveryKey) {
  Scenario s;
  apply_override(s, "material.K=2.5");
  apply_override(s, "perturbation.seed=123456789");
  apply_override(s, "load.lambda_y=0.71");
  const Scenario back = parse_scenario(to_json(s), "roundtrip");
  EXPECT_EQ(to_json(back), to_json(s));
  EXPECT_EQ(back.material.K, 2.5);
  EXPECT_EQ(back.perturbation.seed, 123456789);
}

TEST(Scenario, MeshLargerThanMemoryIsRefusedWithTheEstimate) {
  Scenario s;
  apply_override(s, "mesh.nx=1000");
  apply_override(s, "mesh.ny=1000");
  apply_override(s, "mesh.nz=50");
  try {
    check_memory_fits(s, 1e9);
    FAIL() << "not refused";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("1000 x 1000 x 50"), std::string::npos) << msg;
    EXPECT_NE(msg.find("GB"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(check_memory_fits(s, 1e12));
}

TEST(Scenario, NewtonsMatricesCountInTheMemoryEstimate) {
  // The paper's lattice fits for the dynamics but not for Newton in 24 GB.
  Scenario s;
  s.mesh.nx = s.mesh.ny = 320;
  s.mesh.nz = 41;
  EXPECT_NO_THROW(check_memory_fits(s, 24e9));
  s.dynamics.integrator = Integrator::kNewton;
  EXPECT_GT(estimated_memory_bytes(s), 4e3 * 320 * 320 * 40);
  EXPECT_THROW(check_memory_fits(s, 16e9), ScenarioError);
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

// Every mode's words map to their values and back, and a scenario file
// written with any mode reads back to the same modes.
TEST(ScenarioModes, WordsRoundTripThroughFilesAndParsing) {
  for (const MeshKind k : {MeshKind::kRect, MeshKind::kHex})
    EXPECT_EQ(parse_mode<MeshKind>(mode_name(k)), k);
  for (const ProtocolKind k : {ProtocolKind::kSteps, ProtocolKind::kRelax, ProtocolKind::kRamp,
                               ProtocolKind::kCycle, ProtocolKind::kMold})
    EXPECT_EQ(parse_mode<ProtocolKind>(mode_name(k)), k);
  EXPECT_EQ(parse_mode<Integrator>("newton"), Integrator::kNewton);
  EXPECT_FALSE(parse_mode<Integrator>("gauss").has_value());
  EXPECT_EQ(mode_name(ForceKernel::kAuto), "auto");
  Scenario s;
  s.mesh.kind = MeshKind::kHex;
  s.mesh.nx = 12;
  s.dynamics.integrator = Integrator::kFire;
  s.dynamics.kernel = ForceKernel::kAuto;
  s.mold.pattern = MoldPattern::kSquare;
  s.protocol.kind = ProtocolKind::kMold;
  const std::string text = to_json(s);
  EXPECT_NE(text.find("\"kind\": \"hex\""), std::string::npos) << text;
  const Scenario back = parse_scenario(text, "written");
  EXPECT_EQ(back.mesh.kind, MeshKind::kHex);
  EXPECT_EQ(back.dynamics.integrator, Integrator::kFire);
  EXPECT_EQ(back.dynamics.kernel, ForceKernel::kAuto);
  EXPECT_EQ(back.mold.pattern, MoldPattern::kSquare);
  EXPECT_EQ(back.protocol.kind, ProtocolKind::kMold);
  EXPECT_EQ(to_json(back), text);
}

// The one conversion into the simulation's units.
TEST(PhysicalUnits, ScaleWithTheLatticeSpacingBulkModulusAndThickness) {
  Scenario s;
  s.mesh.a = 0.5;
  s.mesh.nz = 9;  // h = 4
  s.material.K = 25.0;
  s.dynamics.dt_factor = 2.0;
  s.dynamics.gamma = 3.0;
  s.mold.depth = 0.5;
  s.mold.spacing = 2.0;
  s.mold.width = 2.0;
  s.mold.stiffness = 0.5;
  const PhysicalUnits u = physical_units(s);
  EXPECT_DOUBLE_EQ(u.thickness, 4.0);
  EXPECT_DOUBLE_EQ(u.node_mass, 0.125);
  EXPECT_DOUBLE_EQ(u.damping, 0.375);
  EXPECT_DOUBLE_EQ(u.time_step, 2.0 * 0.1 * 0.5 / 5.0);
  EXPECT_DOUBLE_EQ(u.contact_stiffness, 25.0 * 0.125);
  EXPECT_DOUBLE_EQ(u.contact_range, 0.5 / 3.0);
  EXPECT_DOUBLE_EQ(u.mold_depth, 2.0);
  EXPECT_DOUBLE_EQ(u.mold_cell, 8.0);
  EXPECT_DOUBLE_EQ(u.mold_width, 1.0);
  EXPECT_DOUBLE_EQ(u.mold_stiffness, 0.5 * 25.0 * 0.5);
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

// Ambiguous input is refused, not resolved: a key named twice in one object.
TEST(ScenarioInput, RepeatedKeysAreRefused) {
  expect_error(R"({"load": {"lambda_x": 0.5, "lambda_x": 0.6}})", {"lambda_x", "twice"});
  expect_error(R"({"load": {"lambda_x": 0.5}, "load": {"lambda_y": 0.6}})", {"load", "twice"});
  // The same key in two objects is no repetition.
  EXPECT_NO_THROW(parse_scenario(R"({"load": {"lambda_x": 0.6}, "material": {"K": 5}})", "ok"));
}

// A scenario is validated once, whole, after every override: the order of
// --set options never decides whether it is accepted.
TEST(ScenarioInput, TheOrderOfOverridesDoesNotMatter) {
  const std::vector<std::string> a = {"protocol.kind=mold", "mold.pattern=hex"};
  const std::vector<std::string> b = {"mold.pattern=hex", "protocol.kind=mold"};
  Scenario sa, sb;
  apply_overrides(sa, a);
  apply_overrides(sb, b);
  EXPECT_EQ(to_json(sa), to_json(sb));
  Scenario bad;
  EXPECT_THROW(apply_overrides(bad, {"mesh.kind=hex", "mesh.nx=20"}), ScenarioError);
  EXPECT_THROW(apply_overrides(bad, {"mesh.nx=20", "mesh.kind=hex"}), ScenarioError);
}

}  // namespace
}  // namespace sulci
