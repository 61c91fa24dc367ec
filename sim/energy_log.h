#pragma once
/// @file energy_log.h
/// The rows of energy.csv, kept in memory and rewritten atomically, so the
/// file on disk is always complete.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace sulci {

class EnergyLog {
 public:
  /// The CSV header row (without newline).
  static std::string header();
  /// Format one row (without newline); numbers with 17 significant digits.
  static std::string format_row(const Diagnostics& d);

  void add(const Diagnostics& d) { rows_.push_back(format_row(d)); }
  std::size_t size() const { return rows_.size(); }
  /// The whole file's text.
  std::string text() const;
  /// Read the rows of an existing file up to and including `up_to_step`
  /// (to continue a run from its checkpoint). False, with a reason, if the
  /// text is not an energy.csv of this version.
  bool parse(const std::string& text, std::int64_t up_to_step, std::string* error);
  /// Write the file atomically (throws OutputError).
  void write(const std::string& path) const;

 private:
  std::vector<std::string> rows_;
};

}  // namespace sulci
