#include "app/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

#include "common/atomic_file.h"

namespace sulci {

namespace {

// PREFIX, the index in at least six digits, SUFFIX: a series' file name.
std::string numbered_file_name(const std::string& prefix, std::int64_t index,
                               const std::string& suffix) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%06lld", static_cast<long long>(index));
  return prefix + digits + suffix;
}

// PREFIX + 6 to 12 digits + SUFFIX, as printed by %06lld; one name per index.
std::int64_t numbered_index_of(const std::string& name, const std::string& prefix,
                               const std::string& suffix) {
  const std::size_t fixed = prefix.size() + suffix.size();
  if (name.size() < fixed + 6 || name.size() > fixed + 12 ||
      name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  std::int64_t index = 0;
  for (std::size_t k = prefix.size(); k < name.size() - suffix.size(); ++k) {
    if (name[k] < '0' || name[k] > '9') return -1;
    index = index * 10 + (name[k] - '0');
  }
  return name == numbered_file_name(prefix, index, suffix) ? index : -1;
}

}  // namespace

std::int64_t frame_index_of(const std::string& name) {
  return numbered_index_of(name, "frame_", ".png");
}

std::string frame_file_name(std::int64_t index) {
  return numbered_file_name("frame_", index, ".png");
}

std::int64_t stage_index_of(const std::string& name) {
  return numbered_index_of(name, "stage_", ".ckpt");
}

std::string stage_file_name(std::int64_t index) {
  return numbered_file_name("stage_", index, ".ckpt");
}

std::int64_t vtu_index_of(const std::string& name) {
  return numbered_index_of(name, "state_", ".vtu");
}

std::string vtu_file_name(std::int64_t index) {
  return numbered_file_name("state_", index, ".vtu");
}

namespace fs = std::filesystem;

FolderContents run_folder_contents() {
  return {{"energy.csv", "from.txt", "protocol.csv", "scenario.json", "series.pvd", "state.ckpt",
           "status.txt"},
          {},
          true,
          true,
          true};
}

namespace {

// The file NAME a temporary NAME.tmp.PID stands for; empty for any other name.
std::string temporary_target(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 == name.size() ||
      name.find_first_not_of("0123456789", at + 5) != std::string::npos)
    return "";
  return name.substr(0, at);
}

// Remove, in `folder`, the temporaries of the files `ours` names.
template <class Ours>
void remove_temporaries_in(const fs::path& folder, Ours ours) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string target = temporary_target(entry.path().filename().string());
    if (!target.empty() && ours(target) && entry.is_regular_file(ec)) fs::remove(entry.path(), ec);
  }
}

}  // namespace

void remove_stale_temporaries(const std::string& dir, const FolderContents& contents) {
  remove_temporaries_in(dir, [&](const std::string& target) {
    for (const std::string& f : contents.files)
      if (target == f) return true;
    return false;
  });
  // The frames' and the time series' own folders, never through a link.
  std::error_code ec;
  const fs::path frames = fs::path(dir) / "frames", vtu = fs::path(dir) / "vtu",
                 stages = fs::path(dir) / "stages";
  if (contents.frames && fs::is_directory(fs::symlink_status(frames, ec)))
    remove_temporaries_in(frames, [](const std::string& target) {
      return frame_index_of(target) >= 0 || target == "frames.json";
    });
  if (contents.vtu && fs::is_directory(fs::symlink_status(vtu, ec)))
    remove_temporaries_in(vtu, [](const std::string& target) {
      return vtu_index_of(target) >= 0 || target == "series.json";
    });
  if (contents.stages && fs::is_directory(fs::symlink_status(stages, ec)))
    remove_temporaries_in(stages,
                          [](const std::string& target) { return stage_index_of(target) >= 0; });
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
      // A link in a series folder's place points elsewhere, and nothing
      // there is ours: refused before anything is removed.
      for (const auto& [present, folder] :
           {std::pair{contents.frames, "frames"}, std::pair{contents.vtu, "vtu"},
            std::pair{contents.stages, "stages"}})
        if (present && fs::is_symlink(fs::symlink_status(fs::path(dir) / folder, ec)))
          throw OutputError("\"" + dir + "/" + folder +
                            "\" is a symbolic link; --force removes only a run's own "
                            "files, so remove the link first (nothing was removed)");
      // Exactly what this command writes, so no file of an older run is mixed in.
      for (const std::string& f : contents.files)
        if (fs::is_regular_file(fs::symlink_status(fs::path(dir) / f, ec)))
          remove_or_throw(fs::path(dir) / f, false);
      for (const std::string& f : contents.folders)
        if (fs::is_directory(fs::symlink_status(fs::path(dir) / f, ec)))
          remove_or_throw(fs::path(dir) / f, true);
      // A series folder (frames/, vtu/, stages/): its numbered files and its
      // record only.
      auto clear_series = [&](bool present, const char* folder,
                              std::int64_t (*index_of)(const std::string&), const char* record) {
        if (!present) return;
        const fs::path sub = fs::path(dir) / folder;
        if (!fs::is_directory(fs::symlink_status(sub, ec))) return;
        for (const auto& e : fs::directory_iterator(sub, ec))
          if ((index_of(e.path().filename().string()) >= 0 ||
               (record && e.path().filename() == record)) &&
              e.is_regular_file(ec))
            remove_or_throw(e.path(), false);
      };
      clear_series(contents.frames, "frames", frame_index_of, "frames.json");
      clear_series(contents.vtu, "vtu", vtu_index_of, "series.json");
      clear_series(contents.stages, "stages", stage_index_of, nullptr);
      // A stages folder left empty goes too (a run without output.stage_states makes none).
      if (contents.stages && fs::is_directory(fs::symlink_status(fs::path(dir) / "stages", ec)) &&
          fs::is_empty(fs::path(dir) / "stages", ec))
        fs::remove(fs::path(dir) / "stages", ec);
      remove_stale_temporaries(dir, contents);
    }
  } else if (!fs::create_directories(dir, ec)) {
    throw OutputError("cannot create output folder \"" + dir + "\": " + ec.message());
  }
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError("output folder \"" + dir + "\" is not writable");
}

}  // namespace sulci
