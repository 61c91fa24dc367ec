#include "app/morphology_output.h"

#include <cmath>
#include <cstdio>

namespace sulci {

std::string morphology_json(const SulcusMorphology& m, double h) {
  std::string directions;
  for (std::size_t k = 0; k < m.directions.size(); ++k)
    directions += (k ? ", " : "") + std::to_string(m.directions[k]);
  // JSON has no NaN: psi_6 of too few Y's is null.
  char psi6[32] = "null";
  if (!std::isnan(m.psi6)) std::snprintf(psi6, sizeof psi6, "%.4f", m.psi6);
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "{\"Y\": %d, \"T\": %d, \"crossings\": %d, \"other\": %d,\n"
                "    \"directions_15deg_from_x\": [%s], \"axis_share\": %.4f,\n"
                "    \"Y_nearest_over_h\": %.4f, \"Y_nearest_std_over_h\": %.4f, \"Y_psi6\": %s}",
                m.Y, m.T, m.crossings, m.other, directions.c_str(), m.axis_share,
                m.nearest_mean / h, m.nearest_std / h, psi6);
  return buf;
}

RgbaImage skeleton_image(const std::vector<std::uint8_t>& mask, const SulcusAnalysis& a,
                         const SulcusMorphology& m, int nx, int ny, int scale) {
  // Each junction's kind on its cluster's cells: the cluster nearest its centre.
  std::vector<int> kind(std::size_t(nx) * std::size_t(ny), -1);
  for (int c = 0; c < nx * ny; ++c) {
    if (!a.junction[std::size_t(c)]) continue;
    double best = INFINITY;
    for (const JunctionShape& j : m.junctions) {
      double dx = std::abs(c % nx - j.x), dy = std::abs(c / nx - j.y);
      dx = std::min(dx, nx - dx);
      dy = std::min(dy, ny - dy);
      if (dx * dx + dy * dy < best) {
        best = dx * dx + dy * dy;
        kind[std::size_t(c)] = int(j.kind);
      }
    }
  }
  static constexpr std::uint8_t kColours[4][3] = {
      {40, 200, 70}, {250, 150, 20}, {230, 30, 30}, {220, 60, 220}};
  RgbaImage img;
  img.width = nx * scale;
  img.height = ny * scale;
  img.pixels.assign(std::size_t(img.width) * std::size_t(img.height) * 4, 255);
  for (int py = 0; py < img.height; ++py)
    for (int px = 0; px < img.width; ++px) {
      const std::size_t c =
          std::size_t(ny - 1 - py / scale) * std::size_t(nx) + std::size_t(px / scale);
      std::uint8_t rgb[3] = {20, 20, 24};
      if (mask[c]) rgb[0] = rgb[1] = rgb[2] = 90;
      if (a.skeleton[c]) rgb[0] = rgb[1] = rgb[2] = 245;
      if (kind[c] >= 0)
        for (int k = 0; k < 3; ++k) rgb[k] = kColours[kind[c]][k];
      std::uint8_t* p =
          &img.pixels[(std::size_t(py) * std::size_t(img.width) + std::size_t(px)) * 4];
      p[0] = rgb[0];
      p[1] = rgb[1];
      p[2] = rgb[2];
    }
  return img;
}

}  // namespace sulci
