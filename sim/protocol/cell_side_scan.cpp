#include "sim/protocol/cell_side_scan.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/mesh/layer_mesh.h"
#include "sim/protocol/protocol_runner.h"

namespace sulci {

double scan_aspect(const Scenario& base) {
  if (base.mesh.side_x > 0.0 && base.mesh.side_y > 0.0) return base.mesh.side_y / base.mesh.side_x;
  return base.mold.pattern == MoldPattern::kHex ? std::sqrt(3.0) : 1.0;
}

double parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2,
                       double* y_min) {
  // Divided differences: y = y1 + b (x - x1) + c (x - x0)(x - x1) ... in Newton form.
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
  const double c = (d12 - d01) / (x2 - x0);
  if (!(c > 0.0)) {
    *y_min = y1;
    return x1;
  }
  // y(x) = y0 + d01 (x - x0) + c (x - x0)(x - x1)
  const double x = 0.5 * (x0 + x1) - d01 / (2.0 * c);
  const double y = y0 + d01 * (x - x0) + c * (x - x0) * (x - x1);
  if (y < y1 - std::min(y0 - y1, y2 - y1)) {
    *y_min = y1;
    return x1;
  }
  *y_min = y;
  return x;
}

std::pair<std::int64_t, std::int64_t> counts_at_spacing(const Scenario& base, double side_x,
                                                        double side_y) {
  double box_x = 0.0, box_y = 0.0;
  layer_box(base.mesh, &box_x, &box_y);
  const double h = double(base.mesh.nz - 1) * base.mesh.a;
  const bool hex = base.mesh.kind == MeshKind::kHex;
  // Counts past any mesh's limit are capped at one that validate() refuses by name.
  auto nearest = [](double n, std::int64_t multiple, std::int64_t least) {
    n = std::min(n, 1e7);
    return std::max(least, multiple * std::int64_t(std::llround(n / double(multiple))));
  };
  return {nearest(side_x * h * double(base.mesh.nx) / box_x, hex ? 3 : 2, hex ? 6 : 4),
          nearest(side_y * h * double(base.mesh.ny) / box_y, 2, 4)};
}

std::vector<Scenario> side_scenarios(const Scenario& base, const std::vector<double>& sides,
                                     ScanSpacing spacing) {
  if (sides.empty()) throw ScenarioError("the side scan needs at least one side");
  std::vector<double> sorted = sides;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k] == sorted[k - 1])
      throw ScenarioError("scan side " + format_number(sorted[k]) +
                          " is named twice; allowed: each side once");
  const double aspect = scan_aspect(base);
  const double available = available_memory_bytes();
  std::vector<Scenario> out;
  for (double side : sorted) {
    if (!(side > 0.0) || !std::isfinite(side))
      throw ScenarioError("scan side " + format_number(side) +
                          " is invalid: allowed a side > 0 in units of h");
    Scenario s = base;
    s.mesh.side_x = side;
    s.mesh.side_y = side * aspect;
    try {
      if (spacing == ScanSpacing::kFixed)
        std::tie(s.mesh.nx, s.mesh.ny) = counts_at_spacing(base, s.mesh.side_x, s.mesh.side_y);
      validate(s);
      check_memory_fits(s, available);
    } catch (const ScenarioError& e) {
      throw ScenarioError("scan side " + format_number(side) + " h: " + e.what());
    }
    out.push_back(s);
  }
  return out;
}

SideScanResult run_side_scan(const Scenario& base, const std::vector<double>& sides,
                             const std::function<void(const SideScanPoint&)>& on_point,
                             ScanSpacing spacing) {
  SideScanResult r;
  for (const Scenario& s : side_scenarios(base, sides, spacing)) {
    Simulation sim(s);
    ProtocolRunner protocol(sim);
    while (!protocol.done(sim) && sim.step_count() < s.run.steps)
      protocol.after_step(sim, sim.advance(1));
    SideScanPoint p;
    p.side_x = s.mesh.side_x;
    p.side_y = s.mesh.side_y;
    p.nx = s.mesh.nx;
    p.ny = s.mesh.ny;
    p.final = measure_state(sim);
    r.points.push_back(p);
    if (on_point) on_point(p);
  }
  auto ratio = [&](std::size_t k) {
    return r.points[k].final.energy / r.points[k].final.energy_ref;
  };
  std::size_t lo = 0;
  for (std::size_t k = 1; k < r.points.size(); ++k)
    if (ratio(k) < ratio(lo)) lo = k;
  r.best_side = r.points[lo].side_x;
  r.best_energy_ratio = ratio(lo);
  r.interior = lo > 0 && lo + 1 < r.points.size();
  if (r.interior) {
    double y = 0.0;
    const double x = parabola_vertex(r.points[lo - 1].side_x, ratio(lo - 1), r.points[lo].side_x,
                                     ratio(lo), r.points[lo + 1].side_x, ratio(lo + 1), &y);
    // Only a vertex the fit trusts (not the lowest point handed back), finite
    // and between the outer two points, is an optimum; else the lowest point stands.
    const bool moved = x != r.points[lo].side_x || y != ratio(lo);
    if (moved && std::isfinite(x) && std::isfinite(y) && x >= r.points[lo - 1].side_x &&
        x <= r.points[lo + 1].side_x) {
      r.best_side = x;
      r.best_energy_ratio = y;
      r.fitted = true;
    }
  }
  return r;
}

}  // namespace sulci
