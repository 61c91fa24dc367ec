#pragma once
/// @file atomic_file.h
/// Whole-file writes that never leave a half-written file behind: the bytes
/// go to a temporary name beside the target, are flushed, then renamed over it.

#include <stdexcept>
#include <string>
#include <string_view>

namespace sulci {

/// A file could not be written; the message names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Write `bytes` to `path` atomically. Throws OutputError (the old file, if
/// any, is left untouched).
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace sulci
