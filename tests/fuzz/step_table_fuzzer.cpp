// libFuzzer target: any bytes as the energy.csv or protocol.csv that resume
// reads back. Parsing either refuses with a reason or keeps rows whose steps
// rise, each with the header's number of fields, that write back unchanged.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/io/energy_log.h"
#include "sim/protocol/protocol_runner.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 9) return 0;
  // The first byte picks the table, the next eight the checkpoint's step.
  const bool stages = data[0] & 1;
  std::int64_t up_to = 0;
  for (int k = 1; k <= 8; ++k) up_to = (up_to << 8) | data[k];
  const std::string header =
      stages ? sulci::ProtocolRunner::csv_header() : sulci::EnergyLog::header();
  const std::string text =
      header + "\n" + std::string(reinterpret_cast<const char*>(data) + 9, size - 9);
  sulci::StepTable table(header);
  std::string error;
  if (!table.parse(text, up_to, &error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  if (table.size() > 0 && table.last_step() > up_to) std::abort();
  sulci::StepTable again(header);
  if (!again.parse(table.text(), up_to, &error) || again.text() != table.text()) std::abort();
  return 0;
}
