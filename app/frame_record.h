#pragma once
/// @file frame_record.h
/// How a run draws its frames, kept beside them (frames/frames.json) so that
/// `sulci resume` goes on drawing them the same way: every how many steps,
/// the image's size, view, field, range and overlays, and the height the
/// camera was framed on.

#include <cstdint>
#include <string>

#include "app/frame_renderer.h"

namespace sulci {

struct FrameRecord {
  std::int64_t every = 0;  ///< steps between frames
  FrameOptions options;
};

/// The record as JSON text.
std::string frame_record_json(const FrameRecord& record);

/// Parse a record; false with a reason naming what is wrong.
bool parse_frame_record(const std::string& text, FrameRecord* record, std::string* error);

}  // namespace sulci
