#pragma once
/// @file run_records.h
/// The fingerprints a run keeps in its checkpoint of the files it writes
/// beside it (energy.csv, protocol.csv and its frames), and the check that
/// resume makes with them: a row edited, deleted or spliced in, a frame
/// removed or replaced, or frames.json changed, is found and named.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/io/checkpoint.h"
#include "sim/io/step_table.h"

namespace sulci {

/// The numbered files a run has written into a subfolder (the frames, or
/// the VTU time series): the digest of each file by index, and the text of
/// the record beside them (frames/frames.json, vtu/series.json).
class FrameLedger {
 public:
  /// The frames: frames/frame_NNNNNN.png, kept as the record "frames".
  FrameLedger();
  /// Files named by `index_of` in DIR/`folder`, kept as the record `name`.
  FrameLedger(std::string name, std::string folder, std::int64_t (*index_of)(const std::string&));
  /// A frame was written (or written again after a rollback).
  void add(std::int64_t index, const std::string& png_bytes);
  /// The text of frames.json, and its steps between frames.
  void set_record(std::string text, std::int64_t every);
  const std::string& record_text() const { return record_text_; }
  bool empty() const { return every_ == 0; }
  std::int64_t every() const { return every_; }
  /// The indices written, in order, up to step `up_to_step`.
  std::vector<std::int64_t> indices(std::int64_t up_to_step) const;
  /// The fingerprint of frames.json and the frames up to step `up_to_step`.
  RecordDigest digest(std::int64_t up_to_step) const;
  /// Read DIR/folder: every numbered file up to step `up_to_step`, written every
  /// `every` steps as frames.json (`record_text`) says. False, with a reason,
  /// if a frame cannot be read.
  bool load(const std::string& dir, std::string record_text, std::int64_t every,
            std::int64_t up_to_step, std::string* error);

 private:
  std::string name_, folder_;
  std::int64_t (*index_of_)(const std::string&);
  std::string record_text_;
  std::int64_t every_ = 0;
  std::map<std::int64_t, std::uint64_t> frames_;
};

/// The records a run keeps: energy.csv, protocol.csv when `protocol`, and
/// the frames and the VTU time series up to step `up_to_step` when
/// `frames` and `series` hold any.
std::vector<RecordDigest> run_records(const StepTable& energy, const StepTable* protocol,
                                      const FrameLedger* frames, std::int64_t up_to_step,
                                      const FrameLedger* series = nullptr);

/// Compare the checkpoint's records with those found in the folder. False,
/// with a sentence naming the file that disagrees and how.
bool same_run_records(const std::vector<RecordDigest>& stored,
                      const std::vector<RecordDigest>& found, std::string* error);

}  // namespace sulci
