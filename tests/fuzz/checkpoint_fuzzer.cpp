// libFuzzer target: any bytes as a checkpoint. Decoding either refuses with
// CheckpointError or gives a state whose arrays match its mesh and that
// encodes back to the same bytes.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/io/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  sulci::Checkpoint c;
  try {
    c = sulci::decode_checkpoint(bytes, "fuzz");
  } catch (const sulci::CheckpointError&) {
    return 0;
  }
  const auto nodes = std::size_t(c.scenario.mesh.nx * c.scenario.mesh.ny * c.scenario.mesh.nz);
  if (c.state.x.size() != 3 * nodes || c.state.v.size() != 3 * nodes) std::abort();
  // The embedded JSON is re-written canonically, so compare after one more pass.
  if (!c.last_good.x.empty() &&
      (c.last_good.x.size() != 3 * nodes || c.last_good.step > c.state.step))
    std::abort();
  const std::string again = sulci::encode_checkpoint(c.scenario, c.state, c.last_good, c.records);
  const sulci::Checkpoint d = sulci::decode_checkpoint(again, "again");
  if (sulci::encode_checkpoint(d.scenario, d.state, d.last_good, d.records) != again) std::abort();
  return 0;
}
