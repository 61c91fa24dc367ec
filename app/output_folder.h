#pragma once
/// @file output_folder.h
/// Preparing the folder a run writes into: created if missing, never
/// silently overwritten, checked for writability before any work starts.

#include <string>

namespace sulci {

/// Create `dir` (and parents). An existing non-empty folder is refused unless
/// `force`. Throws OutputError naming the folder and the reason.
void prepare_output_folder(const std::string& dir, bool force);

}  // namespace sulci
