#pragma once
/// @file bench_timing.h
/// The benchmark's one clock: the median wall time of repeated calls.

#include <algorithm>
#include <chrono>
#include <vector>

namespace sulci_bench {

/// Median wall seconds of `repeats` calls of body().
template <class F>
double median_seconds(int repeats, F&& body) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    body();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace sulci_bench
