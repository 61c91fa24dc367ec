#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace sulci {

namespace {

constexpr double kPi = 3.14159265358979323846;

double srgb_encode(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// CIELAB (D65) to linear sRGB.
void lab_to_linear_rgb(double L, double a, double b, double rgb[3]) {
  auto finv = [](double t) {
    return t > 6.0 / 29.0 ? t * t * t : 3.0 * (6.0 / 29.0) * (6.0 / 29.0) * (t - 4.0 / 29.0);
  };
  const double fy = (L + 16.0) / 116.0, fx = fy + a / 500.0, fz = fy - b / 200.0;
  const double X = 0.95047 * finv(fx), Y = finv(fy), Z = 1.08883 * finv(fz);
  rgb[0] = 3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z;
  rgb[1] = -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z;
  rgb[2] = 0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z;
}

bool in_gamut(const double rgb[3]) {
  for (int k = 0; k < 3; ++k)
    if (rgb[k] < 0.0 || rgb[k] > 1.0) return false;
  return true;
}

std::array<Rgb8, 256> build_table() {
  std::array<Rgb8, 256> table{};
  for (int i = 0; i < 256; ++i) {
    const double t = i / 255.0;
    const double L = 20.0 + 72.0 * t;
    const double hue = (300.0 - 215.0 * t) * kPi / 180.0;  // blue-violet -> yellow
    // Largest chroma up to a gentle arc that stays in gamut at this lightness.
    double chroma = 20.0 + 40.0 * std::sin(kPi * std::min(1.0, t * 1.1));
    double rgb[3];
    for (;; chroma *= 0.97) {
      lab_to_linear_rgb(L, chroma * std::cos(hue), chroma * std::sin(hue), rgb);
      if (in_gamut(rgb) || chroma < 0.5) break;
    }
    auto to8 = [](double linear) { return std::uint8_t(std::lround(255.0 * srgb_encode(linear))); };
    table[i] = {to8(rgb[0]), to8(rgb[1]), to8(rgb[2])};
  }
  return table;
}

}  // namespace

const std::array<Rgb8, 256>& colormap_table() {
  static const std::array<Rgb8, 256> table = build_table();
  return table;
}

Rgb8 colormap_color(double t) {
  if (!(t >= 0.0)) t = 0.0;  // also NaN
  if (t > 1.0) t = 1.0;
  return colormap_table()[std::size_t(std::min(255.0, std::floor(t * 256.0)))];
}

double lightness_of(Rgb8 c) {
  const double r = srgb_decode(c.r / 255.0), g = srgb_decode(c.g / 255.0),
               b = srgb_decode(c.b / 255.0);
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double f = Y > 216.0 / 24389.0 ? std::cbrt(Y) : (24389.0 / 27.0 * Y + 16.0) / 116.0;
  return 116.0 * f - 16.0;
}

}  // namespace sulci
