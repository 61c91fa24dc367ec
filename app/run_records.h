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

/// The frames a run has written: the digest of each PNG by index, and the
/// text of frames/frames.json.
class FrameLedger {
 public:
  /// A frame was written (or written again after a rollback).
  void add(std::int64_t index, const std::string& png_bytes);
  /// The text of frames.json, and its steps between frames.
  void set_record(std::string text, std::int64_t every);
  const std::string& record_text() const { return record_text_; }
  bool empty() const { return every_ == 0; }
  /// The fingerprint of frames.json and the frames up to step `up_to_step`.
  RecordDigest digest(std::int64_t up_to_step) const;
  /// Read DIR/frames: every frame file up to step `up_to_step`, drawn every
  /// `every` steps as frames.json (`record_text`) says. False, with a reason,
  /// if a frame cannot be read.
  bool load(const std::string& dir, std::string record_text, std::int64_t every,
            std::int64_t up_to_step, std::string* error);

 private:
  std::string record_text_;
  std::int64_t every_ = 0;
  std::map<std::int64_t, std::uint64_t> frames_;
};

/// The records a run keeps: energy.csv, protocol.csv when `protocol`, and
/// the frames up to step `up_to_step` when `frames` holds any.
std::vector<RecordDigest> run_records(const StepTable& energy, const StepTable* protocol,
                                      const FrameLedger* frames, std::int64_t up_to_step);

/// Compare the checkpoint's records with those found in the folder. False,
/// with a sentence naming the file that disagrees and how.
bool same_run_records(const std::vector<RecordDigest>& stored,
                      const std::vector<RecordDigest>& found, std::string* error);

}  // namespace sulci
