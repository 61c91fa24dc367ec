#pragma once
/// @file run_command.h
/// `sulci run`: a scenario stepped headless, writing energy.csv, the
/// resolved scenario.json and state.ckpt into an output folder; and
/// `sulci resume`: the same run continued from that folder's checkpoint.

#include <cstdint>
#include <string>
#include <vector>

#include "app/frame_renderer.h"

namespace sulci {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  std::vector<std::string> overrides;  ///< "section.key=value"
  /// A checkpoint whose positions the run starts from (empty: the
  /// scenario's homogeneous state); its mesh must be the scenario's.
  std::string from;
  int threads = 0;  ///< 0: OpenMP's default
  bool force = false;
  bool quiet = false;
  std::int64_t frames_every =
      0;  ///< write DIR/frames/frame_NNNNNN.png every this many steps (0: none)
  FrameOptions frame;
  /// Write DIR/vtu/state_NNNNNN.vtu every this many steps and list them in
  /// DIR/series.pvd (0: none).
  std::int64_t vtu_every = 0;
  bool vtu_float32 = false;  ///< those files' real arrays in single precision
};

/// With `from`, the run starts at step 0 from the checkpoint's positions at
/// its stretch (at rest, no faults, the first protocol stage, no mold), and
/// the first stage then sets the scenario's stretch on them; DIR/from.txt
/// names the checkpoint.
///
/// Run and return the process exit code (0 done, 2 bad input, 3 stopped by
/// repeated numerical faults, 4 an output could not be written, 130
/// interrupted; a final checkpoint is written in every case but 2).
int run_command(const RunOptions& options);

struct ResumeOptions {
  std::string dir;          ///< output folder of an earlier sulci run
  std::int64_t steps = -1;  ///< new run.steps (-1: keep the scenario's)
  /// Frames every this many steps (-1: as the run drew them, none if it drew none).
  std::int64_t frames_every = -1;
  /// VTU files every this many steps (-1: as the run wrote them, none if it wrote none).
  std::int64_t vtu_every = -1;
  int threads = 0;
  bool quiet = false;
};

/// Continue from DIR/state.ckpt, keeping the rows of DIR/energy.csv up to
/// the checkpoint's step, so the folder ends as an uninterrupted run's would.
int resume_command(const ResumeOptions& options);

}  // namespace sulci
