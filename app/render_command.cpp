#include "app/render_command.h"

#include <cstdio>

#include "common/atomic_file.h"
#include "sim/analysis/surface_snapshot_builder.h"
#include "sim/io/checkpoint.h"

namespace sulci {

int render_command(const std::string& checkpoint, const std::string& out_png,
                   const FrameOptions& options) {
  Checkpoint c;
  try {
    // Not over the checkpoint itself, nor any other file that is not a PNG.
    check_replaceable(out_png, "\x89PNG\r\n\x1a\n", "a PNG image");
  } catch (const OutputError& e) {
    std::fprintf(stderr, "sulci render: %s\n", e.what());
    return 4;
  }
  try {
    c = load_checkpoint(checkpoint);
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "sulci render: %s\n", e.what());
    return 2;
  }
  try {
    Simulation sim(c.scenario);
    sim.restore(c.state);
    FrameRenderer frames(options);
    write_png(out_png, frames.render(make_surface_snapshot(sim)));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "sulci render: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci render: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "sulci render: wrote %s (%d x %d)\n", out_png.c_str(), options.width,
               options.height);
  return 0;
}

}  // namespace sulci
