#pragma once
/// @file export_command.h
/// `sulci export STATE.ckpt --vtu FILE.vtu`: a saved state for ParaView.

#include <string>

namespace sulci {

/// Returns 0 written, 2 an unreadable checkpoint or unwritable file.
int export_command(const std::string& checkpoint, const std::string& vtu_path);

}  // namespace sulci
