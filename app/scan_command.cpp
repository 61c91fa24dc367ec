#include "app/scan_command.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/output_folder.h"
#include "app/thread_option.h"
#include "common/atomic_file.h"
#include "sim/mesh/layer_mesh.h"
#include "sim/protocol/cell_side_scan.h"

namespace sulci {

namespace {

bool parse_number(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(*v);
}

// With --fixed-spacing the node counts are rounded to ones the mesh closes,
// so a cell's spacing can differ from the scenario's: say where by over 5 %.
void warn_spacing_drift(const Scenario& base, const std::vector<Scenario>& cells, const char* who) {
  double bx = 0.0, by = 0.0;
  layer_box(base.mesh, &bx, &by);
  const double ax = bx / double(base.mesh.nx), ay = by / double(base.mesh.ny);
  for (const Scenario& c : cells) {
    double cx = 0.0, cy = 0.0;
    layer_box(c.mesh, &cx, &cy);
    const double rx = cx / double(c.mesh.nx) / ax, ry = cy / double(c.mesh.ny) / ay;
    if (std::abs(rx - 1.0) > 0.05 || std::abs(ry - 1.0) > 0.05)
      std::fprintf(stderr,
                   "%s: warning: side %.4g h has %lld x %lld nodes, so its in-plane spacing is "
                   "%.3f x %.3f of the scenario's (the nearest counts the mesh closes)\n",
                   who, c.mesh.side_x, static_cast<long long>(c.mesh.nx),
                   static_cast<long long>(c.mesh.ny), rx, ry);
  }
}

}  // namespace

bool parse_side_list(const std::string& text, std::vector<double>* sides, std::string* error) {
  sides->clear();
  const auto colon = text.find(':');
  if (colon != std::string::npos) {
    const auto second = text.find(':', colon + 1);
    double from, to, step;
    if (second == std::string::npos || !parse_number(text.substr(0, colon), &from) ||
        !parse_number(text.substr(colon + 1, second - colon - 1), &to) ||
        !parse_number(text.substr(second + 1), &step) || !(step > 0.0) || !(to >= from) ||
        (to - from) / step > 999 + 1e-9) {
      *error = "--sides \"" + text +
               "\" is invalid: expected from:to:step with 0 < from <= to and step > 0 (at most "
               "1000 sides)";
      return false;
    }
    for (int k = 0; from + k * step <= to + 1e-9 * step; ++k) sides->push_back(from + k * step);
  } else {
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
      double v;
      if (!parse_number(item, &v)) {
        *error = "--sides: \"" + item + "\" is not a number; expected e.g. 2,2.5,3 or 2:3:0.25";
        return false;
      }
      sides->push_back(v);
    }
  }
  if (sides->size() > 1000) {
    *error = "--sides names " + std::to_string(sides->size()) + " sides; allowed: at most 1000";
    return false;
  }
  for (double v : *sides)
    if (!(v > 0.0)) {
      *error = "--sides: every side must be > 0 (in units of h)";
      return false;
    }
  if (sides->empty()) {
    *error = "--sides is empty";
    return false;
  }
  // A side named twice is ambiguous (and would make the parabola divide by 0).
  std::vector<double> sorted = *sides;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k] == sorted[k - 1]) {
      *error = "--sides names " + std::to_string(sorted[k]) + " twice; allowed: each side once";
      return false;
    }
  return true;
}

int scan_command(const ScanOptions& o) {
  const char* who = "sulci scan";
  Scenario base;
  std::vector<double> sides;
  std::string error;
  try {
    base = load_scenario_file(o.scenario_path);
    apply_overrides(base, o.overrides);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  // The scan sets each point's sides from --sides; the scenario's sides,
  // when both are given, only set their aspect. One alone would be dropped.
  if ((base.mesh.side_x > 0.0) != (base.mesh.side_y > 0.0)) {
    std::fprintf(stderr,
                 "%s: mesh.side_%s = %g is not used by a scan: --sides sets each point's sides; "
                 "allowed: neither side (square cells, or the hex cell's own aspect), or both "
                 "(their ratio sets the aspect)\n",
                 who, base.mesh.side_x > 0.0 ? "x" : "y",
                 base.mesh.side_x > 0.0 ? base.mesh.side_x : base.mesh.side_y);
    return 2;
  }
  if (!parse_side_list(o.sides, &sides, &error)) {
    std::fprintf(stderr, "%s: %s\n", who, error.c_str());
    return 2;
  }
  if (!set_threads(o.threads, who)) return 2;
  std::string csv =
      "side_x,side_y,step,energy_ratio,energy,energy_ref,residual,contacts,sulci_I,sulci_Y,"
      "networks,junctions,nx,ny\n";
  const std::string path = o.out_dir + "/scan.csv";
  const ScanSpacing spacing = o.fixed_spacing ? ScanSpacing::kFixed : ScanSpacing::kNodeCounts;
  try {
    // Every side is checked before the folder is made or any cell is run.
    const std::vector<Scenario> cells = side_scenarios(base, sides, spacing);
    if (o.fixed_spacing) warn_spacing_drift(base, cells, who);
    prepare_output_folder(o.out_dir, o.force, {{"scan.csv", "scenario.json"}, {}, false});
    write_file_atomically(o.out_dir + "/scenario.json", to_json(base));
    const SideScanResult r = run_side_scan(
        base, sides,
        [&](const SideScanPoint& p) {
          const Diagnostics& d = p.final;
          char row[512];
          std::snprintf(row, sizeof row,
                        "%.17g,%.17g,%lld,%.17g,%.17g,%.17g,%.17g,%lld,%d,%d,%d,%d,%lld,%lld\n",
                        p.side_x, p.side_y, static_cast<long long>(d.step), d.energy / d.energy_ref,
                        d.energy, d.energy_ref, d.residual, static_cast<long long>(d.contacts),
                        d.sulci.I, d.sulci.Y, d.sulci.networks, d.sulci.junctions,
                        static_cast<long long>(p.nx), static_cast<long long>(p.ny));
          csv += row;
          write_file_atomically(path, csv);
          std::fprintf(
              stderr,
              "%s: side %.4g h (%lld x %lld nodes): U/U_ref %.6f after %lld steps, %d I, %d Y\n",
              who, p.side_x, static_cast<long long>(p.nx), static_cast<long long>(p.ny),
              d.energy / d.energy_ref, static_cast<long long>(d.step), d.sulci.I, d.sulci.Y);
        },
        o.fixed_spacing ? ScanSpacing::kFixed : ScanSpacing::kNodeCounts);
    std::fprintf(stderr, "%s: lowest energy U/U_ref %.6f at side %.4g h%s; table in %s\n", who,
                 r.best_energy_ratio, r.best_side,
                 r.fitted     ? " (parabola through the lowest three)"
                 : r.interior ? " (the lowest side: the lowest three do not fit a parabola)"
                              : " (an end of the scan: widen it)",
                 path.c_str());
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  } catch (const SimulationFault& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 3;
  }
  return 0;
}

}  // namespace sulci
