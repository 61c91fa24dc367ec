#pragma once
/// @file thread_option.h
/// The headless commands' --threads option: checked, then handed to OpenMP.

#include <omp.h>

#include <cstdio>

namespace sulci {

/// False, with the allowed range on stderr, for a count outside 0 to 1024;
/// 0 keeps all cores.
inline bool set_threads(int threads, const char* who) {
  if (threads < 0 || threads > 1024) {
    std::fprintf(stderr, "%s: --threads = %d is invalid: allowed 1 to 1024, or 0 for all cores\n",
                 who, threads);
    return false;
  }
  if (threads > 0) omp_set_num_threads(threads);
  return true;
}

}  // namespace sulci
