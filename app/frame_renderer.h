#pragma once
/// @file frame_renderer.h
/// Offscreen frames of a simulation: an OSMesa context, the surface
/// renderer and one camera kept for a whole sequence of frames.

#include <memory>
#include <optional>
#include <string>

#include "common/png_image.h"
#include "render/offscreen_context.h"
#include "render/surface_renderer.h"

namespace sulci {

/// Default render settings with the colour range fixed by the homogeneous
/// state (the window's default too).
inline RenderSettings physical_settings() {
  RenderSettings s;
  s.physical_range = true;
  s.auto_range = false;
  return s;
}

/// How frames look; shared by `sulci render` and `sulci run --frames`.
struct FrameOptions {
  int width = 1280, height = 720;
  CameraPreset view = CameraPreset::kOblique;
  /// The colour range is the physical one unless a command line says otherwise.
  RenderSettings settings = physical_settings();
  /// Mean surface height the camera is framed on (< 0: the first frame's).
  double frame_height = -1.0;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const FrameOptions& options);  ///< throws RenderError
  /// Render a snapshot; the camera is framed on the first one (or on
  /// options.frame_height) and kept.
  RgbaImage render(const SurfaceSnapshot& snapshot);
  /// The mean surface height the camera was framed on (-1 before the first frame).
  double framed_height() const { return framed_height_; }

 private:
  FrameOptions options_;
  OffscreenContext context_;
  SurfaceRenderer renderer_;
  std::optional<OrbitCamera> camera_;
  double framed_height_ = -1.0;
};

/// Parse "lo:hi" into a fixed colour range, or "physical" or "percentile";
/// false if malformed or lo >= hi.
bool parse_color_range(const std::string& text, RenderSettings* settings);

}  // namespace sulci
