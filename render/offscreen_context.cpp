#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <string>

#include "render/surface_renderer.h"

namespace sulci {

namespace {
void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}
}  // namespace

OffscreenContext::OffscreenContext(int width, int height) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
  resize(width, height);
  std::string missing;
  if (!load_gl_api(gl_, osmesa_proc, &missing))
    throw RenderError("the OSMesa context lacks " + missing);
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::resize(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw RenderError("image size " + std::to_string(width) + " x " + std::to_string(height) +
                      " is invalid: allowed 1 to 16384 pixels per side");
  buffer_.assign(std::size_t(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width, height))
    throw RenderError("OSMesa could not make its context current");
  width_ = width;
  height_ = height;
}

}  // namespace sulci
