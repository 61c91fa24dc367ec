#pragma once
/// @file png_image.h
/// PNG encoding and decoding of RGBA images (rows top-down) through stb.

#include <cstdint>
#include <string>
#include <vector>

namespace sulci {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< RGBA, rows top-down
};

/// The PNG file's bytes.
std::string encode_png(const RgbaImage& image);

/// Decode PNG bytes; returns false for anything that is not a PNG.
bool decode_png(const std::string& bytes, RgbaImage* image);

/// Write a PNG atomically (throws OutputError).
void write_png(const std::string& path, const RgbaImage& image);

}  // namespace sulci
