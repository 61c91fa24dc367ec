#pragma once
/// @file progress_bar.h
/// A one-line progress report on stderr: redrawn in place on a terminal,
/// a line every tenth of the run otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace sulci {

class ProgressBar {
 public:
  ProgressBar(std::int64_t total, bool quiet);
  /// Report progress `done` of total with a short status text.
  void update(std::int64_t done, const std::string& status);
  /// End the line.
  void finish();

 private:
  std::int64_t total_;
  bool quiet_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace sulci
