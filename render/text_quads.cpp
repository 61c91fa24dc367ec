#include "render/text_quads.h"

#include <stb_easy_font.h>

#include <vector>

namespace sulci {

std::vector<PixelRect> text_rects(const std::string& text, float x, float y, float scale) {
  // stb_easy_font emits quads of four vertices (x, y, z, rgba bytes), 16 bytes
  // each, and silently drops the quads that do not fit. Its "about 270 bytes
  // a character" is an average: a short label of stroke-rich glyphs ("0" has
  // seven strokes, 448 bytes) lost strokes, and "20" read "2E". Room for 16
  // strokes a character is more than any glyph has.
  std::vector<char> buffer(text.size() * 16 * 64 + 64);
  std::string copy = text;
  const int quads =
      stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, buffer.data(), int(buffer.size()));
  std::vector<PixelRect> rects;
  rects.reserve(std::size_t(quads));
  for (int q = 0; q < quads; ++q) {
    const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 64);
    const float* v2 = reinterpret_cast<const float*>(buffer.data() + q * 64 + 32);
    rects.push_back({x + v0[0] * scale, y + v0[1] * scale, x + v2[0] * scale, y + v2[1] * scale});
  }
  return rects;
}

}  // namespace sulci
