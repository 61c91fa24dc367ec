#pragma once
/// @file step_table.h
/// A CSV table whose first column is the step at which each row was taken,
/// kept in memory and rewritten atomically (so the file on disk is always
/// complete), and read back up to a checkpoint's step to continue a run.

#include <cstdint>
#include <string>
#include <vector>

namespace sulci {

class StepTable {
 public:
  /// `header` is the first row, without newline; its first column is "step".
  explicit StepTable(std::string header) : header_(std::move(header)) {}

  const std::string& header() const { return header_; }
  void add_row(std::string row) { rows_.push_back(std::move(row)); }
  std::size_t size() const { return rows_.size(); }
  /// The step of the last row, or -1 with none.
  std::int64_t last_step() const;
  const std::vector<std::string>& rows() const { return rows_; }
  /// Drop the rows taken after `step` (a rollback went back before them).
  void truncate_after(std::int64_t step);
  /// The digest of the rows (each with its end of line), for checkpoints.
  std::uint64_t digest() const;
  /// The whole file's text.
  std::string text() const;
  /// Keep the rows of an existing file up to and including `up_to_step`.
  /// False, with a reason, if the header differs, or a row has no step, the
  /// wrong number of fields, a field that is not a finite number or a word,
  /// a step not above the one before, or no end of line.
  bool parse(const std::string& text, std::int64_t up_to_step, std::string* error);
  /// Write the file atomically (throws OutputError).
  void write(const std::string& path) const;

 private:
  std::string header_;
  std::vector<std::string> rows_;
};

}  // namespace sulci
