#include "app/output_folder.h"

#include <unistd.h>

#include <filesystem>

#include "common/atomic_file.h"

namespace sulci {

void prepare_output_folder(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw OutputError("output \"" + dir + "\" exists and is not a folder");
    if (!force && !fs::is_empty(dir, ec))
      throw OutputError(
          "output folder \"" + dir +
          "\" already holds files; choose another --out or pass --force to overwrite them");
  } else if (!fs::create_directories(dir, ec)) {
    throw OutputError("cannot create output folder \"" + dir + "\": " + ec.message());
  }
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError("output folder \"" + dir + "\" is not writable");
}

}  // namespace sulci
