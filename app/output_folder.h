#pragma once
/// @file output_folder.h
/// Preparing the folder a command writes into: created if missing, never
/// silently overwritten, checked for writability before any work starts.

#include <cstdint>
#include <string>
#include <vector>

namespace sulci {

/// What a command writes into its folder, for --force to clear.
struct FolderContents {
  std::vector<std::string> files;    ///< file names in the folder
  std::vector<std::string> folders;  ///< subfolders the command writes whole
  bool frames = false;               ///< frames/frame_NNNNNN.png and frames/frames.json
  bool vtu = false;                  ///< vtu/state_NNNNNN.vtu and vtu/series.json
  bool stages = false;               ///< stages/stage_NNNNNN.ckpt (output.stage_states)
};

/// The index of a frame file's name (frame_NNNNNN.png, 6 to 12 digits), or
/// -1 for any other name.
std::int64_t frame_index_of(const std::string& name);

/// The name of frame `index` (frame_NNNNNN.png, at least six digits).
std::string frame_file_name(std::int64_t index);

/// The stage of a stage state's name (stage_NNNNNN.ckpt, 6 to 12 digits),
/// or -1 for any other name.
std::int64_t stage_index_of(const std::string& name);

/// The name of stage `index`'s state (stage_NNNNNN.ckpt).
std::string stage_file_name(std::int64_t index);

/// The index of a time-series file's name (state_NNNNNN.vtu, 6 to 12
/// digits), or -1 for any other name.
std::int64_t vtu_index_of(const std::string& name);

/// The name of time-series file `index` (state_NNNNNN.vtu).
std::string vtu_file_name(std::int64_t index);

/// What `sulci run` writes.
FolderContents run_folder_contents();

/// Create `dir` (and parents). An existing non-empty folder is refused
/// unless `force`, which removes exactly what the command writes
/// (`contents`, and temporaries of those files left by a killed run) and
/// nothing else. Throws OutputError naming the folder and the reason.
void prepare_output_folder(const std::string& dir, bool force, const FolderContents& contents);

/// Hold `dir` (created if missing) for this process until it exits: an
/// advisory lock on the folder itself, so a second run or resume into the
/// same folder is refused instead of mixing its files with the first's.
/// Throws OutputError naming the folder when another process holds it.
void hold_output_folder(const std::string& dir);

/// Remove the temporaries (NAME.tmp.PID) of `contents`' files that a killed
/// run left in `dir`, and in its frames/ and vtu/ folders.
void remove_stale_temporaries(const std::string& dir, const FolderContents& contents);

}  // namespace sulci
