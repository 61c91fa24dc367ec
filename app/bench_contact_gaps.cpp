#include "app/bench_contact_gaps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <vector>

#include "app/bench_state.h"
#include "sim/contact/contact_model.h"
#include "sim/contact/contact_pair_batch.h"
#include "sim/contact/surface_geometry.h"
#include "sim/dynamics/simulation.h"

namespace sulci_bench {

namespace {

// The histogram of one state's pairs in range; throws what Simulation throws.
int print_gaps(const std::string& path, const sulci::Checkpoint& c) {
  sulci::Simulation sim(c.scenario);
  sim.restore(c.state);
  if (!sim.contact()) {
    std::fprintf(stderr, "sulci_bench: %s has contact disabled (contact.enabled = false)\n",
                 path.c_str());
    return 2;
  }
  // diagnostics() evaluates the contact forces, which pairs_in_range needs.
  const sulci::Diagnostics d = sim.diagnostics();
  std::vector<sulci::ContactModel::PairInRange> pairs;
  sim.contact()->pairs_in_range(sim.state().x.data(), pairs);
  const double range = sim.contact()->params().range;
  // Half-decades of g from 1 down to 1e-8, the last bin holding the rest.
  constexpr int kBins = 17;
  std::int64_t count[kBins][2] = {}, shallow = 0, outside = 0;
  for (const sulci::ContactModel::PairInRange& p : pairs) {
    sulci::PairBatchResult out;
    sulci::evaluate_one_pair(p.vertex_triangle, p.corner, nullptr, out);
    const double g = 1.0 - out.distance[0] / range;
    // A pair in range has 0 < g <= 1; anything else is counted apart.
    if (!(g > 0.0 && g <= 1.0)) {
      ++outside;
      continue;
    }
    ++count[std::min(kBins - 1, int(-2.0 * std::log10(g)))][p.vertex_triangle ? 0 : 1];
    shallow += g < 0.05;
  }
  std::printf("sulci_bench --contact-gaps: %s, %zu pairs in range (d_c = %.6g, U/U_ref %.6f)\n",
              path.c_str(), pairs.size(), range, d.energy / d.energy_ref);
  std::printf("%-24s %16s %10s\n", "g = 1 - d / d_c", "vertex-triangle", "edge-edge");
  for (int b = 0; b < kBins; ++b) {
    if (count[b][0] + count[b][1] == 0) continue;
    const double hi = std::pow(10.0, -0.5 * b), lo = b + 1 < kBins ? hi / std::sqrt(10.0) : 0.0;
    std::printf("(%-9.3g, %9.3g] %16lld %10lld\n", lo, hi, static_cast<long long>(count[b][0]),
                static_cast<long long>(count[b][1]));
  }
  if (outside > 0)
    std::printf("pairs listed in range with g outside (0, 1]: %lld\n",
                static_cast<long long>(outside));
  std::printf("pairs with g < 0.05 (within 5 %% of the range): %lld of %zu (%.1f %%)\n",
              static_cast<long long>(shallow), pairs.size(),
              pairs.empty() ? 0.0 : 100.0 * double(shallow) / double(pairs.size()));
  return 0;
}

}  // namespace

int bench_contact_gaps(const std::string& path) {
  sulci::Checkpoint c;
  if (!read_state(path, c)) return 2;
  try {
    return print_gaps(path, c);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci_bench: %s: %s\n", path.c_str(), e.what());
    return 2;
  }
}

}  // namespace sulci_bench
