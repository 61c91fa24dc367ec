#include "sim/analysis/sulcus_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "sim/analysis/periodic_raster.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

namespace {

using Grid = PeriodicRaster;

void dilate(Grid& g) {
  std::vector<std::uint8_t> out = g.v;
  for (int c = 0; c < g.nx * g.ny; ++c)
    if (!g.v[c])
      for (int n : g.neighbours(c)) out[c] |= g.v[n];
  g.v = out;
}

void thin(Grid& g) {
  // Zhang-Suen: two sub-passes until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int> remove;
      for (int c = 0; c < g.nx * g.ny; ++c) {
        if (!g.v[c]) continue;
        const auto nb = g.neighbours(c);
        int p[8];
        for (int k = 0; k < 8; ++k) p[k] = g.v[nb[k]] != 0;
        const int b = p[0] + p[1] + p[2] + p[3] + p[4] + p[5] + p[6] + p[7];
        int a = 0;
        for (int k = 0; k < 8; ++k) a += !p[k] && p[(k + 1) % 8];
        if (b < 2 || b > 6 || a != 1) continue;
        const bool ok = pass == 0 ? (!(p[0] && p[2] && p[4]) && !(p[2] && p[4] && p[6]))
                                  : (!(p[0] && p[2] && p[6]) && !(p[0] && p[4] && p[6]));
        if (ok) remove.push_back(c);
      }
      for (int c : remove) g.v[c] = 0;
      changed = changed || !remove.empty();
    }
  }
}

void prune(Grid& g, int length) {
  for (int it = 0; it < length; ++it) {
    std::vector<int> ends;
    for (int c = 0; c < g.nx * g.ny; ++c)
      if (g.v[c] && g.count(c) <= 1) ends.push_back(c);
    for (int c : ends) g.v[c] = 0;
  }
}

// Connected components (8-neighbour) of the cells where keep(c) holds.
template <class Keep>
std::vector<int> components(const Grid& g, Keep&& keep, int* count) {
  std::vector<int> label(g.v.size(), -1);
  *count = 0;
  std::vector<int> stack;
  for (int c = 0; c < int(g.v.size()); ++c) {
    if (!keep(c) || label[c] >= 0) continue;
    label[c] = *count;
    stack.push_back(c);
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      for (int n : g.neighbours(x))
        if (keep(n) && label[n] < 0) {
          label[n] = *count;
          stack.push_back(n);
        }
    }
    ++*count;
  }
  return label;
}

}  // namespace

SulcusAnalysis analyse_sulci(const std::vector<std::uint8_t>& mask, int nx, int ny) {
  Grid g{nx, ny, mask};
  for (auto& b : g.v) b = b != 0;
  dilate(g);
  thin(g);
  prune(g, kSpur);

  SulcusAnalysis out;
  out.skeleton = g.v;
  out.junction.assign(g.v.size(), 0);
  for (int c = 0; c < nx * ny; ++c) out.junction[c] = g.v[c] && g.crossings(c) >= 3;

  int ncomp = 0, nclust = 0, nbranch = 0;
  const auto comp = components(
      g, [&](int c) { return g.v[c] != 0; }, &ncomp);
  const auto clust = components(
      g, [&](int c) { return out.junction[c] != 0; }, &nclust);
  const auto branch = components(
      g, [&](int c) { return g.v[c] && !out.junction[c]; }, &nbranch);

  // Per branch: the junction clusters it touches and its end nodes.
  std::vector<std::set<int>> touches(nbranch);
  std::vector<int> ends(nbranch, 0);
  for (int c = 0; c < nx * ny; ++c) {
    if (branch[c] < 0) continue;
    if (g.count(c) <= 1) ++ends[branch[c]];
    for (int n : g.neighbours(c))
      if (clust[n] >= 0) touches[branch[c]].insert(clust[n]);
  }
  // Junction graph per component: vertices are clusters and branch ends,
  // each branch a vertex joined to its terminals (a loop back to a single
  // cluster is joined to it twice).
  std::vector<long> vertices(ncomp, 0), edges(ncomp, 0), junctions(ncomp, 0);
  std::vector<int> any_cell_of_cluster(nclust, -1), any_cell_of_branch(nbranch, -1);
  for (int c = 0; c < nx * ny; ++c) {
    if (clust[c] >= 0 && any_cell_of_cluster[clust[c]] < 0) any_cell_of_cluster[clust[c]] = c;
    if (branch[c] >= 0 && any_cell_of_branch[branch[c]] < 0) any_cell_of_branch[branch[c]] = c;
  }
  for (int k = 0; k < nclust; ++k) {
    ++junctions[comp[any_cell_of_cluster[k]]];
    ++vertices[comp[any_cell_of_cluster[k]]];
  }
  for (int b = 0; b < nbranch; ++b) {
    const int c = comp[any_cell_of_branch[b]];
    int terminals = int(touches[b].size()) + ends[b];
    if (touches[b].size() == 1 && ends[b] == 0) terminals = 2;
    vertices[c] += 1 + ends[b];
    edges[c] += terminals;
  }
  for (int c = 0; c < ncomp; ++c) {
    out.counts.junctions += int(junctions[c]);
    if (junctions[c] == 0)
      ++out.counts.I;
    else if (edges[c] - vertices[c] + 1 > 0)
      ++out.counts.networks;
    else
      out.counts.Y += int(junctions[c]);
  }
  return out;
}

std::vector<std::uint8_t> sulcus_mask(const Simulation& sim) {
  // In-contact nodes and nodes sunk well below the mean surface, placed
  // where they are now: the surface folded into a sulcus lies under its
  // line, so the line comes out thin.
  const TetMesh& m = sim.mesh();
  const auto& flags = sim.contact_flags();
  const auto& x = sim.state().x;
  std::vector<std::uint8_t> mask(flags.size(), 0);
  const int s0 = m.first_surface_node();
  double mean = 0.0;
  for (std::size_t k = 0; k < flags.size(); ++k) mean += x[3 * (s0 + k) + 2];
  mean /= double(flags.size());
  const double deep = mean - kSulcusDepth * m.a;
  for (std::size_t k = 0; k < flags.size(); ++k) {
    if (!flags[k] && !(x[3 * (s0 + k) + 2] < deep)) continue;
    const double px = x[3 * (s0 + k)], py = x[3 * (s0 + k) + 1];
    const int i = int(std::floor(px / m.dx + 0.5)), j = int(std::floor(py / m.dy + 0.5));
    mask[std::size_t(((j % m.ny) + m.ny) % m.ny) * m.nx + std::size_t(((i % m.nx) + m.nx) % m.nx)] =
        1;
  }
  return mask;
}

SulcusCounts count_sulci(Simulation& sim) {
  sim.evaluate_forces();
  return analyse_sulci(sulcus_mask(sim), sim.mesh().nx, sim.mesh().ny).counts;
}

Diagnostics measure_state(Simulation& sim) {
  Diagnostics d = sim.diagnostics();
  if (sim.contact()) d.sulci = analyse_sulci(sulcus_mask(sim), sim.mesh().nx, sim.mesh().ny).counts;
  return d;
}

}  // namespace sulci
