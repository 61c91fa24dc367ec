#pragma once
/// @file scan_command.h
/// `sulci scan SCENARIO --sides LIST --out DIR`: the scenario's protocol
/// run on unit cells of each side (sim/protocol/cell_side_scan.h); DIR/scan.csv holds one
/// row per side and the command prints the side of lowest energy.

#include <string>
#include <vector>

namespace sulci {

struct ScanOptions {
  std::string scenario_path;
  std::string sides;  ///< "2,2.5,3" or "from:to:step" (inclusive), in units of h
  std::string out_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  bool force = false;
  bool fixed_spacing = false;  ///< keep the scenario's in-plane spacing, not its node counts
};

/// Parse a side list; false with a reason when it is not one.
bool parse_side_list(const std::string& text, std::vector<double>* sides, std::string* error);

/// Returns 0 done, 2 bad input or unwritable folder, 3 a run stopped on repeated faults.
int scan_command(const ScanOptions& options);

}  // namespace sulci
