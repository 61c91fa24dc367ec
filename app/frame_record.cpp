#include "app/frame_record.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace sulci {

std::string frame_record_json(const FrameRecord& r) {
  const FrameOptions& o = r.options;
  nlohmann::ordered_json j;
  j["every"] = r.every;
  j["width"] = o.width;
  j["height"] = o.height;
  j["view"] = o.view == CameraPreset::kTop ? "top" : "oblique";
  j["field"] = surface_field_name(o.settings.field);
  j["auto_range"] = o.settings.auto_range;
  j["physical_range"] = o.settings.physical_range;
  j["range_lo"] = o.settings.range_lo;
  j["range_hi"] = o.settings.range_hi;
  j["tile"] = o.settings.tile;
  j["color_bar"] = o.settings.color_bar;
  j["caption"] = o.settings.caption;
  j["sides"] = o.settings.sides;
  j["frame_height"] = o.frame_height;
  return j.dump(2) + "\n";
}

bool parse_frame_record(const std::string& text, FrameRecord* record, std::string* error) {
  try {
    const auto j = nlohmann::json::parse(text);
    FrameRecord r;
    FrameOptions& o = r.options;
    r.every = j.at("every").get<std::int64_t>();
    o.width = j.at("width").get<int>();
    o.height = j.at("height").get<int>();
    o.settings.auto_range = j.at("auto_range").get<bool>();
    o.settings.range_lo = j.at("range_lo").get<float>();
    o.settings.range_hi = j.at("range_hi").get<float>();
    // Records written before the physical range lack the key: their frames
    // keep the range they were drawn with.
    o.settings.physical_range = j.value("physical_range", false);
    o.settings.tile = j.at("tile").get<bool>();
    o.settings.color_bar = j.at("color_bar").get<bool>();
    o.settings.caption = j.at("caption").get<bool>();
    // Records written before the cut sides were drawn lack the key: their
    // frames go on without them.
    o.settings.sides = j.value("sides", false);
    o.frame_height = j.at("frame_height").get<double>();
    const bool sizes = o.width >= 1 && o.width <= 16384 && o.height >= 1 && o.height <= 16384;
    const bool range = o.settings.physical_range || o.settings.auto_range ||
                       (std::isfinite(o.settings.range_lo) && std::isfinite(o.settings.range_hi) &&
                        o.settings.range_lo < o.settings.range_hi);
    if (r.every < 1 || !sizes || !range || !std::isfinite(o.frame_height) ||
        !parse_camera_preset(j.at("view").get<std::string>(), &o.view) ||
        !parse_surface_field(j.at("field").get<std::string>(), &o.settings.field)) {
      *error = "holds a value out of range (every >= 1, sides 1 to 16384, a known view and field)";
      return false;
    }
    *record = r;
    return true;
  } catch (const std::exception& e) {
    *error = std::string("is not a frame record: ") + e.what();
    return false;
  }
}

}  // namespace sulci
