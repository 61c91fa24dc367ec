#pragma once
/// @file offscreen_context.h
/// An OpenGL 3.3 core context with no display, through OSMesa (Mesa's
/// software rasteriser). Its GL functions come from OSMesaGetProcAddress.

#include <cstdint>
#include <vector>

#include "render/gl_api.h"

namespace sulci {

class OffscreenContext {
 public:
  /// Create a context drawing into a width x height RGBA buffer and make it
  /// current. Throws RenderError.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Change the buffer size (and make the context current again).
  void resize(int width, int height);

  const GlApi& gl() const { return gl_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  GlApi gl_;
};

}  // namespace sulci
