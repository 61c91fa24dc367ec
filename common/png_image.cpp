#include "common/png_image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>

#include "common/atomic_file.h"

namespace sulci {

std::string encode_png(const RgbaImage& image) {
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   std::size_t(size));
      },
      &out, image.width, image.height, 4, image.pixels.data(), image.width * 4);
  return out;
}

bool decode_png(const std::string& bytes, RgbaImage* image) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              int(bytes.size()), &w, &h, &channels, 4);
  if (!data) return false;
  image->width = w;
  image->height = h;
  image->pixels.assign(data, data + std::size_t(w) * h * 4);
  stbi_image_free(data);
  return true;
}

void write_png(const std::string& path, const RgbaImage& image) {
  write_file_atomically(path, encode_png(image));
}

}  // namespace sulci
