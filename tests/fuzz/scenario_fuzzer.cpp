// libFuzzer target: any bytes as a scenario file. Parsing either refuses
// with ScenarioError or gives a scenario that validates and survives a
// round trip through JSON unchanged; its protocol section either is
// refused or expands into a bounded list of stages.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/protocol/protocol_runner.h"
#include "sim/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sulci::Scenario s;
  try {
    s = sulci::parse_scenario(text, "fuzz");
  } catch (const sulci::ScenarioError&) {
    return 0;
  }
  sulci::validate(s);
  const std::string once = sulci::to_json(s);
  if (sulci::to_json(sulci::parse_scenario(once, "round trip")) != once) std::abort();
  try {
    const auto stages = sulci::protocol_stages(s);
    if (stages.empty() || stages.size() > 2 * std::size_t(sulci::kMaxProtocolStages) + 2)
      std::abort();
  } catch (const sulci::ScenarioError&) {
  }
  return 0;
}
