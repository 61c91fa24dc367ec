#pragma once
/// @file run_command.h
/// `sulci run`: a scenario stepped headless, writing energy.csv, the
/// resolved scenario.json and state.ckpt into an output folder.

#include <cstdint>
#include <string>
#include <vector>

#include "app/frame_renderer.h"

namespace sulci {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  std::vector<std::string> overrides;  ///< "section.key=value"
  int threads = 0;                     ///< 0: OpenMP's default
  bool force = false;
  bool quiet = false;
  std::int64_t frames_every = 0;  ///< write DIR/frames/frame_NNNNNN.png every this many steps (0: none)
  FrameOptions frame;
};

/// Run and return the process exit code (0 done, 2 bad input, 3 stopped by
/// repeated numerical faults, 4 an output could not be written, 130
/// interrupted; a final checkpoint is written in every case but 2).
int run_command(const RunOptions& options);

}  // namespace sulci
