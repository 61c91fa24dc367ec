#include "render/text_quads.h"

#include <gtest/gtest.h>

#include <string>

namespace sulci {
namespace {

// Every glyph keeps all its strokes however short the text: a single "0"
// once lost strokes to a buffer sized for an average glyph ("20" read "2E").
TEST(TextQuads, ShortLabelsKeepEveryStroke) {
  for (char c = 33; c < 127; ++c) {
    const std::string one(1, c), many(12, c);
    EXPECT_EQ(text_rects(one, 0, 0, 1).size() * 12, text_rects(many, 0, 0, 1).size())
        << "glyph '" << c << "'";
  }
  EXPECT_EQ(text_rects("0", 0, 0, 1).size() + text_rects("2", 0, 0, 1).size(),
            text_rects("20", 0, 0, 1).size());
}

TEST(TextQuads, ScaleAndOriginMoveTheRectangles) {
  const auto a = text_rects("7", 0, 0, 1), b = text_rects("7", 10, 20, 2);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  EXPECT_FLOAT_EQ(b[0].x0, 10 + 2 * a[0].x0);
  EXPECT_FLOAT_EQ(b[0].y1, 20 + 2 * a[0].y1);
}

}  // namespace
}  // namespace sulci
