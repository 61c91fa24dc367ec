#pragma once
/// @file atomic_file.h
/// Whole files: writes that never leave a half-written file behind (the
/// bytes go to a temporary name beside the target, are flushed, then renamed
/// over it), and reads of a whole file into memory.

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

/// A command replaces only files of the kind it writes: throws OutputError
/// if `path` is an existing regular file that does not start with
/// `signature` (`kind` names what it would have to be). A new path passes;
/// special files are refused by write_file_atomically itself.
void check_replaceable(const std::string& path, std::string_view signature,
                       const std::string& kind);

/// Read a whole file; false if it cannot be opened or read.
bool read_whole_file(const std::string& path, std::string* bytes);

}  // namespace sulci
