#include "common/surface_snapshot.h"

namespace sulci {

namespace {
constexpr const char* kNames[4] = {"stress", "height", "energy", "contact"};
constexpr const char* kLabels[4] = {"compressive stress / mu", "height / a", "energy density / mu",
                                    "self-contact"};
}  // namespace

bool parse_surface_field(const std::string& name, SurfaceField* field) {
  for (int k = 0; k < 4; ++k)
    if (name == kNames[k]) {
      *field = SurfaceField(k);
      return true;
    }
  return false;
}

const char* surface_field_name(SurfaceField f) {
  return kNames[int(f)];
}
const char* surface_field_label(SurfaceField f) {
  return kLabels[int(f)];
}

}  // namespace sulci
