#include "render/gl_api.h"

namespace sulci {

bool load_gl_api(GlApi& gl, GlProcLoader loader, std::string* missing) {
#define SULCI_GL_LOAD(type, name)                       \
  gl.name = reinterpret_cast<type>(loader("gl" #name)); \
  if (!gl.name) {                                       \
    if (missing) *missing = "gl" #name;                 \
    return false;                                       \
  }
  SULCI_GL_FUNCTIONS(SULCI_GL_LOAD)
#undef SULCI_GL_LOAD
  return true;
}

}  // namespace sulci
