#pragma once
/// @file render_command.h
/// `sulci render STATE.ckpt --out frame.png`: a saved state drawn offscreen.

#include <string>

#include "app/frame_renderer.h"

namespace sulci {

/// Returns the exit code: 0 written, 2 bad input, 4 not written.
int render_command(const std::string& checkpoint, const std::string& out_png,
                   const FrameOptions& options);

}  // namespace sulci
