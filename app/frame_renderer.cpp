#include "app/frame_renderer.h"

#include <cmath>
#include <cstdlib>

namespace sulci {

FrameRenderer::FrameRenderer(const FrameOptions& options)
    : options_(options), context_(options.width, options.height), renderer_(context_.gl()) {}

RgbaImage FrameRenderer::render(const SurfaceSnapshot& snapshot) {
  renderer_.set_surface(snapshot);
  if (!camera_) {
    const float tiles = options_.settings.tile ? 2.0f : 1.0f;
    framed_height_ =
        options_.frame_height >= 0.0 ? options_.frame_height : double(snapshot.mean_height);
    // With the cut sides the oblique view shows the whole block, base included.
    camera_ = (options_.settings.sides ? OrbitCamera::framing_whole_block : OrbitCamera::framing)(
        options_.view, tiles * snapshot.box_x, tiles * snapshot.box_y, float(framed_height_));
  }
  renderer_.draw(options_.settings, *camera_, options_.width, options_.height);
  RgbaImage image;
  image.width = options_.width;
  image.height = options_.height;
  image.pixels = renderer_.read_pixels(options_.width, options_.height);
  return image;
}

bool parse_color_range(const std::string& text, RenderSettings* settings) {
  if (text == "physical" || text == "percentile") {
    settings->physical_range = text == "physical";
    settings->auto_range = !settings->physical_range;
    return true;
  }
  const auto colon = text.find(':');
  if (colon == std::string::npos) return false;
  char* end = nullptr;
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  const double lo = std::strtod(a.c_str(), &end);
  if (a.empty() || *end) return false;
  const double hi = std::strtod(b.c_str(), &end);
  if (b.empty() || *end) return false;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) return false;
  settings->physical_range = settings->auto_range = false;
  settings->range_lo = float(lo);
  settings->range_hi = float(hi);
  return true;
}

}  // namespace sulci
