#pragma once
/// @file digest.h
/// A 64-bit FNV-1a digest of bytes: the checksum of checkpoints and the
/// fingerprint a checkpoint keeps of the files written beside it. It
/// detects accidents and edits, it is not a cryptographic hash.

#include <cstdint>
#include <string_view>

namespace sulci {

inline constexpr std::uint64_t kDigestStart = 0xcbf29ce484222325ull;

/// The digest of `bytes`, continuing from `from` (kDigestStart for a fresh one).
std::uint64_t digest_bytes(std::string_view bytes, std::uint64_t from = kDigestStart);

/// Continue a digest with a number's eight bytes (little-endian).
std::uint64_t digest_number(std::uint64_t value, std::uint64_t from);

}  // namespace sulci
