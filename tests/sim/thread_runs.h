#pragma once
// A fresh run with a given number of OpenMP threads, for the determinism
// tests (1 against 2 threads must give the same bits).
#include <omp.h>

#include <cstdint>

#include "sim/dynamics/simulation.h"

namespace sulci::testing {

struct ThreadRun {
  DynamicState state;
  Diagnostics diagnostics;
};

/// `steps` steps of a fresh simulation of s on `threads` threads; two
/// threads are set again afterwards.
inline ThreadRun run_with_threads(const Scenario& s, int threads, std::int64_t steps) {
  omp_set_num_threads(threads);
  Simulation sim(s);
  sim.advance(steps);
  ThreadRun r{sim.state(), sim.diagnostics()};
  omp_set_num_threads(2);
  return r;
}

}  // namespace sulci::testing
