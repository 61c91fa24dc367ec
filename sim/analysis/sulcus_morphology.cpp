#include "sim/analysis/sulcus_morphology.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "sim/analysis/periodic_raster.h"

namespace sulci {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// A cell reached by a walk, with its position unwrapped from where the walk began.
struct Reached {
  int cell;
  int i, j;
};

// The junction clusters (8-connected junction cells), each with its cells
// unwrapped relative to its first.
std::vector<std::vector<Reached>> clusters(const PeriodicRaster& g,
                                           const std::vector<std::uint8_t>& junction,
                                           std::vector<int>& cluster_of) {
  std::vector<std::vector<Reached>> out;
  cluster_of.assign(junction.size(), -1);
  for (int c = 0; c < g.nx * g.ny; ++c) {
    if (!junction[std::size_t(c)] || cluster_of[std::size_t(c)] >= 0) continue;
    const int id = int(out.size());
    out.push_back({{c, c % g.nx, c / g.nx}});
    cluster_of[std::size_t(c)] = id;
    for (std::size_t k = 0; k < out.back().size(); ++k) {
      const Reached r = out.back()[k];
      for (int n = 0; n < 8; ++n) {
        const int m = g.at(r.i + PeriodicRaster::kDi[n], r.j + PeriodicRaster::kDj[n]);
        if (!junction[std::size_t(m)] || cluster_of[std::size_t(m)] >= 0) continue;
        cluster_of[std::size_t(m)] = id;
        out.back().push_back({m, r.i + PeriodicRaster::kDi[n], r.j + PeriodicRaster::kDj[n]});
      }
    }
  }
  return out;
}

// Follow a branch from `start` (entered from `from`) for up to `steps`
// cells through branch cells with two neighbours; returns where it stopped.
Reached follow(const PeriodicRaster& g, const std::vector<std::uint8_t>& junction, Reached start,
               int from, int steps) {
  Reached at = start;
  int previous = from;
  for (int s = 0; s < steps; ++s) {
    if (junction[std::size_t(at.cell)] || g.count(at.cell) != 2) break;
    bool moved = false;
    for (int n = 0; n < 8 && !moved; ++n) {
      const int m = g.at(at.i + PeriodicRaster::kDi[n], at.j + PeriodicRaster::kDj[n]);
      if (!g.v[std::size_t(m)] || m == previous || m == at.cell) continue;
      previous = at.cell;
      at = {m, at.i + PeriodicRaster::kDi[n], at.j + PeriodicRaster::kDj[n]};
      moved = true;
    }
    if (!moved) break;
  }
  return at;
}

// Follow an arm out of junction cluster `id` from its first branch cell:
// each step to the neighbouring branch cell farthest from the centre
// (ci, cj), if that is farther than the cell it leaves, for up to `steps`
// steps or until the next junction is reached.
Reached follow_arm(const PeriodicRaster& g, const std::vector<std::uint8_t>& junction,
                   const std::vector<int>& cluster_of, int id, Reached start, double ci, double cj,
                   int steps) {
  const auto distance2 = [&](int i, int j) { return (i - ci) * (i - ci) + (j - cj) * (j - cj); };
  Reached at = start;
  for (int s = 0; s < steps; ++s) {
    double best = distance2(at.i, at.j);
    Reached next = at;
    bool other_junction = false;
    for (int n = 0; n < 8; ++n) {
      const int i = at.i + PeriodicRaster::kDi[n], j = at.j + PeriodicRaster::kDj[n];
      const int m = g.at(i, j);
      if (junction[std::size_t(m)] && cluster_of[std::size_t(m)] != id) other_junction = true;
      if (!g.v[std::size_t(m)] || junction[std::size_t(m)]) continue;
      if (distance2(i, j) > best) {
        best = distance2(i, j);
        next = {m, i, j};
      }
    }
    if (other_junction || next.cell == at.cell) break;
    at = next;
  }
  return at;
}

JunctionKind kind_of(const std::vector<double>& gaps) {
  if (gaps.size() == 4) return JunctionKind::kCrossing;
  if (gaps.size() != 3) return JunctionKind::kOther;
  if (std::all_of(gaps.begin(), gaps.end(), [](double g) { return std::abs(g - 120.0) <= 25.0; }))
    return JunctionKind::kY;
  return *std::max_element(gaps.begin(), gaps.end()) >= 150.0 ? JunctionKind::kT
                                                              : JunctionKind::kOther;
}

// The arms of one cluster: its neighbouring branch cells, grouped where
// they touch, each group followed out along its branch.
JunctionShape shape_of(const PeriodicRaster& g, const std::vector<std::uint8_t>& junction,
                       const std::vector<int>& cluster_of, int id,
                       const std::vector<Reached>& cluster, double sx, double sy) {
  JunctionShape s;
  double ci = 0.0, cj = 0.0;
  for (const Reached& r : cluster) {
    ci += r.i;
    cj += r.j;
  }
  ci /= double(cluster.size());
  cj /= double(cluster.size());
  s.x = std::fmod(ci + g.nx, double(g.nx));
  s.y = std::fmod(cj + g.ny, double(g.ny));
  // Branch cells next to the cluster.
  std::vector<Reached> starts;
  for (const Reached& r : cluster)
    for (int n = 0; n < 8; ++n) {
      const int m = g.at(r.i + PeriodicRaster::kDi[n], r.j + PeriodicRaster::kDj[n]);
      if (!g.v[std::size_t(m)] || junction[std::size_t(m)]) continue;
      if (std::any_of(starts.begin(), starts.end(), [m](const Reached& q) { return q.cell == m; }))
        continue;
      starts.push_back({m, r.i + PeriodicRaster::kDi[n], r.j + PeriodicRaster::kDj[n]});
    }
  // Start cells side by side are one arm; diagonal ones are two, as in the
  // crossing number that made the junction.
  std::vector<int> arm(starts.size(), -1);
  int arms = 0;
  for (std::size_t a = 0; a < starts.size(); ++a) {
    if (arm[a] >= 0) continue;
    arm[a] = arms;
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t b = 0; b < starts.size(); ++b) {
        if (arm[b] >= 0) continue;
        for (std::size_t c = 0; c < starts.size(); ++c)
          if (arm[c] == arms &&
              std::abs(starts[b].i - starts[c].i) + std::abs(starts[b].j - starts[c].j) == 1) {
            arm[b] = arms;
            grew = true;
            break;
          }
      }
    }
    ++arms;
  }
  std::vector<double> angles;
  for (int k = 0; k < arms; ++k) {
    const std::size_t first = std::size_t(std::find(arm.begin(), arm.end(), k) - arm.begin());
    const Reached end = follow_arm(g, junction, cluster_of, id, starts[first], ci, cj, kArmLength);
    angles.push_back(std::atan2((end.j - cj) * sy, (end.i - ci) * sx) * kDegrees);
  }
  std::sort(angles.begin(), angles.end());
  for (std::size_t k = 0; k < angles.size(); ++k)
    s.gaps.push_back(k + 1 < angles.size() ? angles[k + 1] - angles[k]
                                           : angles.front() + 360.0 - angles[k]);
  s.kind = kind_of(s.gaps);
  return s;
}

}  // namespace

CentreArrangement centre_arrangement(const std::vector<std::pair<double, double>>& centres,
                                     double box_x, double box_y) {
  CentreArrangement out;
  if (centres.size() < 2) return out;
  // psi_6 needs six neighbours: with fewer it measures nothing.
  if (centres.size() < 7) out.psi6 = NAN;
  double sum = 0.0, sum2 = 0.0, psi = 0.0;
  for (std::size_t p = 0; p < centres.size(); ++p) {
    // Distance and bond angle to every other centre's nearest periodic image.
    std::vector<std::pair<double, double>> near;
    for (std::size_t q = 0; q < centres.size(); ++q) {
      if (q == p) continue;
      double dx = centres[q].first - centres[p].first, dy = centres[q].second - centres[p].second;
      dx -= box_x * std::round(dx / box_x);
      dy -= box_y * std::round(dy / box_y);
      near.emplace_back(std::hypot(dx, dy), std::atan2(dy, dx));
    }
    std::sort(near.begin(), near.end());
    sum += near.front().first;
    sum2 += near.front().first * near.front().first;
    const std::size_t k = std::min<std::size_t>(6, near.size());
    std::complex<double> order = 0.0;
    for (std::size_t b = 0; b < k; ++b) order += std::polar(1.0, 6.0 * near[b].second);
    psi += std::abs(order) / double(k);
  }
  const double n = double(centres.size());
  out.nearest_mean = sum / n;
  out.nearest_std = std::sqrt(std::max(0.0, sum2 / n - out.nearest_mean * out.nearest_mean));
  if (!std::isnan(out.psi6)) out.psi6 = psi / n;
  return out;
}

SulcusMorphology measure_morphology(const SulcusAnalysis& a, int nx, int ny, double sx, double sy) {
  const PeriodicRaster g{nx, ny, a.skeleton};
  SulcusMorphology m;
  std::vector<int> cluster_of;
  const auto all = clusters(g, a.junction, cluster_of);
  for (std::size_t id = 0; id < all.size(); ++id) {
    m.junctions.push_back(shape_of(g, a.junction, cluster_of, int(id), all[id], sx, sy));
    switch (m.junctions.back().kind) {
      case JunctionKind::kY:
        ++m.Y;
        break;
      case JunctionKind::kT:
        ++m.T;
        break;
      case JunctionKind::kCrossing:
        ++m.crossings;
        break;
      case JunctionKind::kOther:
        ++m.other;
        break;
    }
  }

  // Directions: the chord through each plain branch cell.
  int counted = 0, near_axis = 0;
  for (int c = 0; c < nx * ny; ++c) {
    if (!g.v[std::size_t(c)] || a.junction[std::size_t(c)] || g.count(c) != 2) continue;
    Reached ends[2];
    int found = 0;
    const Reached here{c, c % nx, c / nx};
    for (int n = 0; n < 8 && found < 2; ++n) {
      const Reached next{g.at(here.i + PeriodicRaster::kDi[n], here.j + PeriodicRaster::kDj[n]),
                         here.i + PeriodicRaster::kDi[n], here.j + PeriodicRaster::kDj[n]};
      if (g.v[std::size_t(next.cell)]) ends[found++] = follow(g, a.junction, next, c, kChord - 1);
    }
    double angle =
        std::atan2((ends[1].j - ends[0].j) * sy, (ends[1].i - ends[0].i) * sx) * kDegrees;
    angle = std::fmod(angle + 360.0, 180.0);
    ++m.directions[std::size_t(std::min(11, int(angle / 15.0)))];
    ++counted;
    near_axis += angle < 15.0 || angle >= 165.0 || std::abs(angle - 90.0) < 15.0;
  }
  m.axis_share = counted ? double(near_axis) / counted : 0.0;

  std::vector<std::pair<double, double>> ys;
  for (const JunctionShape& j : m.junctions)
    if (j.kind == JunctionKind::kY) ys.emplace_back(j.x * sx, j.y * sy);
  const CentreArrangement c = centre_arrangement(ys, nx * sx, ny * sy);
  m.nearest_mean = c.nearest_mean;
  m.nearest_std = c.nearest_std;
  m.psi6 = c.psi6;
  return m;
}

}  // namespace sulci
