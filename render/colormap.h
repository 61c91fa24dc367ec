#pragma once
/// @file colormap.h
/// Sulci's own perceptually uniform colormap: 256 colours along a path in
/// CIELAB whose lightness rises linearly from 20 to 92 while the hue turns
/// from deep blue through magenta and orange to pale yellow, with moderate
/// chroma kept inside the sRGB gamut. Equal steps in value give equal steps
/// in lightness, so no false edges appear in smooth stress fields.

#include <array>
#include <cstdint>

namespace sulci {

struct Rgb8 {
  std::uint8_t r, g, b;
};

/// The 256-entry table (computed once).
const std::array<Rgb8, 256>& colormap_table();

/// Colour for t in [0, 1] (clamped): the nearest table entry, as the
/// renderer's texture lookup returns it.
Rgb8 colormap_color(double t);

/// CIELAB lightness L* of an sRGB colour (for tests of uniformity).
double lightness_of(Rgb8 c);

}  // namespace sulci
