#pragma once
/// @file bench_state.h
/// The benchmarks' reading of a saved state.

#include <cstdio>
#include <exception>
#include <string>

#include "sim/io/checkpoint.h"

namespace sulci_bench {

/// Reads the checkpoint at `path` into `out`; false, with the reason on
/// stderr, where it cannot be read.
inline bool read_state(const std::string& path, sulci::Checkpoint& out) {
  try {
    out = sulci::load_checkpoint(path);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci_bench: %s\n", e.what());
    return false;
  }
}

}  // namespace sulci_bench
