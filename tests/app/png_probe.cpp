// png_probe FILE X0 Y0 X1 Y1: the spread of the colours in a rectangle of a
// PNG (pixels x0 <= x < x1, y0 <= y < y1, rows top-down), for shell tests
// that check what a screenshot shows. Prints "spread S distinct N mean R G B":
// S the largest max - min over the three channels, N the distinct colours.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "common/atomic_file.h"
#include "common/png_image.h"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: png_probe FILE X0 Y0 X1 Y1\n");
    return 2;
  }
  std::string bytes;
  sulci::RgbaImage image;
  if (!sulci::read_whole_file(argv[1], &bytes) || !sulci::decode_png(bytes, &image)) {
    std::fprintf(stderr, "png_probe: %s is not a readable PNG\n", argv[1]);
    return 2;
  }
  const int x0 = std::atoi(argv[2]), y0 = std::atoi(argv[3]), x1 = std::atoi(argv[4]),
            y1 = std::atoi(argv[5]);
  if (!(0 <= x0 && x0 < x1 && x1 <= image.width && 0 <= y0 && y0 < y1 && y1 <= image.height)) {
    std::fprintf(stderr, "png_probe: the rectangle is not inside the %d x %d image\n", image.width,
                 image.height);
    return 2;
  }
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  double sum[3] = {0, 0, 0};
  std::set<int> colours;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = &image.pixels[(std::size_t(y) * image.width + x) * 4];
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], int(p[c]));
        hi[c] = std::max(hi[c], int(p[c]));
        sum[c] += p[c];
      }
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  const double n = double(x1 - x0) * (y1 - y0);
  const int spread = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  std::printf("spread %d distinct %zu mean %.0f %.0f %.0f\n", spread, colours.size(), sum[0] / n,
              sum[1] / n, sum[2] / n);
  return 0;
}
