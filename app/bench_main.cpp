// sulci_bench: nanoseconds per tetrahedron per step of the force pass and of
// a whole step, with 1 and 2 threads, median of repeats. A benchmark, not a test.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace {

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

}  // namespace

int main(int argc, char** argv) {
  int nx = 100, ny = 100, nz = 21, repeats = 7, steps = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (k == "--nx") nx = v;
    else if (k == "--ny") ny = v;
    else if (k == "--nz") nz = v;
    else if (k == "--repeats") repeats = v;
    else {
      std::fprintf(stderr, "usage: sulci_bench [--nx N] [--ny N] [--nz N] [--repeats R]\n");
      return 2;
    }
  }
  sulci::Scenario s;
  s.mesh.nx = nx;
  s.mesh.ny = ny;
  s.mesh.nz = nz;
  sulci::Simulation sim(s);
  const double tets = double(sim.mesh().tets.size());
  std::printf("sulci_bench: %d x %d x %d nodes, %.0f tetrahedra, median of %d repeats of %d steps\n", nx,
              ny, nz, tets, repeats, steps);
  std::printf("%-28s %8s %14s\n", "benchmark", "threads", "ns/tet/step");
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const double force = median_seconds(repeats, [&] {
      for (int i = 0; i < steps; ++i) sim.evaluate_forces();
    });
    const double step = median_seconds(repeats, [&] { sim.advance(steps); });
    std::printf("%-28s %8d %14.2f\n", "force pass (elastic)", threads, force / steps / tets * 1e9);
    std::printf("%-28s %8d %14.2f\n", "whole step (damped)", threads, step / steps / tets * 1e9);
  }
  return 0;
}
