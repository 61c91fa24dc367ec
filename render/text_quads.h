#pragma once
/// @file text_quads.h
/// Text as axis-aligned rectangles in pixel coordinates (stb_easy_font's
/// bitmap strokes), for the labels of colour bars and captions.

#include <string>
#include <vector>

namespace sulci {

struct PixelRect {
  float x0, y0, x1, y1;  ///< top-left and bottom-right corners, y down
};

/// Rectangles drawing `text` with its top-left corner at (x, y); one font
/// pixel is `scale` screen pixels (glyphs are about 7 font pixels tall).
std::vector<PixelRect> text_rects(const std::string& text, float x, float y, float scale);

}  // namespace sulci
