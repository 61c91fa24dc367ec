#include "app/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace sulci {

ProgressBar::ProgressBar(std::int64_t total, bool quiet)
    : total_(total > 0 ? total : 1), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

void ProgressBar::update(std::int64_t done, const std::string& status) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double frac = double(done) / double(total_);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? double(done) / elapsed : 0.0;
  const double eta = rate > 0 ? double(total_ - done) / rate : 0.0;
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
    last_draw_ = now;
    const int width = 30, filled = int(frac * width);
    std::fprintf(stderr, "\r[%.*s%.*s] %3d%% step %lld/%lld  %.0f steps/s  ETA %.0fs  %s   ",
                 filled, "##############################", width - filled,
                 "..............................", int(frac * 100), static_cast<long long>(done),
                 static_cast<long long>(total_), rate, eta, status.c_str());
  } else {
    const int decile = int(frac * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%3d%% step %lld/%lld  %.0f steps/s  %s\n", decile * 10,
                 static_cast<long long>(done), static_cast<long long>(total_), rate,
                 status.c_str());
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace sulci
