#include "common/digest.h"

namespace sulci {

std::uint64_t digest_bytes(std::string_view bytes, std::uint64_t from) {
  std::uint64_t h = from;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t digest_number(std::uint64_t value, std::uint64_t from) {
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((value >> (8 * i)) & 0xff);
  return digest_bytes(std::string_view(bytes, 8), from);
}

}  // namespace sulci
