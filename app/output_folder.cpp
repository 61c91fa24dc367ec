#include "app/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/atomic_file.h"

namespace sulci {

std::int64_t frame_index_of(const std::string& name) {
  // frame_ + 6 to 12 digits + .png, as printed by %06lld.
  const std::size_t digits = name.size() - 10;
  if (name.size() < 16 || name.size() > 22 || name.compare(0, 6, "frame_") != 0 ||
      name.compare(name.size() - 4, 4, ".png") != 0)
    return -1;
  std::int64_t index = 0;
  for (std::size_t k = 6; k < 6 + digits; ++k) {
    if (name[k] < '0' || name[k] > '9') return -1;
    index = index * 10 + (name[k] - '0');
  }
  return name == frame_file_name(index) ? index : -1;  // one name per index
}

std::string frame_file_name(std::int64_t index) {
  char name[40];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(index));
  return name;
}

namespace fs = std::filesystem;

FolderContents run_folder_contents() {
  return {{"energy.csv", "from.txt", "protocol.csv", "scenario.json", "state.ckpt", "status.txt"},
          {},
          true};
}

void remove_stale_temporaries(const std::string& dir, const FolderContents& contents) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    for (const std::string& f : contents.files)
      if (name.size() > f.size() + 5 && name.compare(0, f.size() + 5, f + ".tmp.") == 0 &&
          name.find_first_not_of("0123456789", f.size() + 5) == std::string::npos &&
          entry.is_regular_file(ec))
        fs::remove(entry.path(), ec);
  }
}

namespace {

void remove_or_throw(const fs::path& p, bool whole) {
  std::error_code ec;
  if (whole)
    fs::remove_all(p, ec);
  else
    fs::remove(p, ec);
  if (ec) throw OutputError("--force cannot remove \"" + p.string() + "\": " + ec.message());
}

}  // namespace

void hold_output_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw OutputError("cannot open output folder \"" + dir + "\": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw OutputError("output folder \"" + dir +
                      "\" is being written by another sulci process; wait for it to end, or "
                      "choose another --out");
  }
  // The descriptor stays open, and the lock held, until the process exits.
}

void prepare_output_folder(const std::string& dir, bool force, const FolderContents& contents) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw OutputError("output \"" + dir + "\" exists and is not a folder");
    if (!fs::is_empty(dir, ec)) {
      if (!force)
        throw OutputError(
            "output folder \"" + dir +
            "\" already holds files; choose another --out or pass --force to overwrite them");
      // Exactly what this command writes, so no file of an older run is mixed in.
      for (const std::string& f : contents.files)
        if (fs::is_regular_file(fs::symlink_status(fs::path(dir) / f, ec)))
          remove_or_throw(fs::path(dir) / f, false);
      for (const std::string& f : contents.folders)
        if (fs::is_directory(fs::symlink_status(fs::path(dir) / f, ec)))
          remove_or_throw(fs::path(dir) / f, true);
      // A link in place of frames/ points elsewhere: nothing there is ours.
      if (contents.frames && fs::is_symlink(fs::symlink_status(fs::path(dir) / "frames", ec)))
        throw OutputError("\"" + dir +
                          "/frames\" is a symbolic link; --force removes only a run's own "
                          "files, so remove the link first");
      if (contents.frames && fs::is_directory(fs::path(dir) / "frames", ec)) {
        for (const auto& e : fs::directory_iterator(fs::path(dir) / "frames", ec))
          if ((frame_index_of(e.path().filename().string()) >= 0 ||
               e.path().filename() == "frames.json") &&
              e.is_regular_file(ec))
            remove_or_throw(e.path(), false);
      }
      remove_stale_temporaries(dir, contents);
    }
  } else if (!fs::create_directories(dir, ec)) {
    throw OutputError("cannot create output folder \"" + dir + "\": " + ec.message());
  }
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError("output folder \"" + dir + "\" is not writable");
}

}  // namespace sulci
