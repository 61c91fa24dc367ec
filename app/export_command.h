#pragma once
/// @file export_command.h
/// `sulci export STATE.ckpt --vtu FILE.vtu [--ascii]`: a saved state for ParaView.

#include <string>

#include "sim/io/vtu_export.h"

namespace sulci {

/// Returns 0 written, 2 an unreadable checkpoint or unwritable file.
int export_command(const std::string& checkpoint, const std::string& vtu_path,
                   VtuFormat format = VtuFormat::kBinary);

}  // namespace sulci
