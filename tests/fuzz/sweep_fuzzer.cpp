// libFuzzer target: any bytes as a sweep spec. Expanding either refuses
// with ScenarioError or gives at most kMaxSweepJobs jobs, each a valid
// scenario carrying one value per varied key.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/protocol/sweep_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sulci::SweepPlan plan;
  try {
    plan = sulci::expand_sweep(text, "fuzz", "/nonexistent-fuzz-folder");
  } catch (const sulci::ScenarioError&) {
    return 0;
  }
  if (plan.jobs.empty() || plan.jobs.size() > std::size_t(sulci::kMaxSweepJobs)) std::abort();
  for (const auto& job : plan.jobs) {
    sulci::validate(job.scenario);  // throws (and so fails) if a job is invalid
    if (job.values.size() != plan.varied.size()) std::abort();
  }
  return 0;
}
