#include "sim/scenario/scenario.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "common/atomic_file.h"
#include "sim/scenario/strict_json.h"

namespace sulci {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string range_text(const ScenarioField& f) {
  if (std::holds_alternative<bool*>(f.value)) return "true or false";
  if (!f.choices.empty()) {
    std::string r = "one of";
    for (const auto& c : f.choices) r += " \"" + c + "\"";
    return r;
  }
  const bool integer = std::holds_alternative<std::int64_t*>(f.value);
  std::string r = integer ? "an integer in " : "a number in ";
  r += f.min_exclusive ? "(" : "[";
  r += format_number(f.min) + ", " +
       (f.max == kInf ? std::string("inf)") : format_number(f.max) + "]");
  return r;
}

[[noreturn]] void fail(const ScenarioField& f, const std::string& value,
                       const std::string& why = "") {
  throw ScenarioError(f.key + " = " + value + " is invalid: " + (why.empty() ? "" : why + "; ") +
                      "allowed: " + range_text(f));
}

void check_range(const ScenarioField& f, double v, const std::string& shown) {
  if (!std::isfinite(v)) fail(f, shown, "not a finite number");
  const bool low = f.min_exclusive ? !(v > f.min) : !(v >= f.min);
  if (low || v > f.max) fail(f, shown);
}

// Assign a JSON value to a field, checking its type and range.
void assign(ScenarioField& f, const json& j) {
  const std::string shown = j.dump();
  if (auto* p = std::get_if<std::int64_t*>(&f.value)) {
    // An integral float (1e12, 16.0) is the integer it names; 7.5 is not one.
    if (j.is_number_float()) {
      const double d = j.get<double>();
      if (!std::isfinite(d) || d != std::floor(d)) fail(f, shown, "not an integer");
      check_range(f, d, shown);
      **p = std::int64_t(d);
      return;
    }
    if (!j.is_number_integer()) fail(f, shown, "not an integer");
    const std::int64_t v = j.get<std::int64_t>();
    check_range(f, double(v), shown);
    // Exactly, not through double: 2^53 + 1 is above a bound of 2^53.
    if (v > std::int64_t(f.max) || v < std::int64_t(f.min)) fail(f, shown);
    **p = v;
  } else if (auto* d = std::get_if<double*>(&f.value)) {
    if (!j.is_number()) fail(f, shown, "not a number");
    const double v = j.get<double>();
    check_range(f, v, shown);
    **d = v;
  } else if (auto* b = std::get_if<bool*>(&f.value)) {
    if (!j.is_boolean()) fail(f, shown, "not true or false");
    **b = j.get<bool>();
  } else {
    const ModeRef& m = std::get<ModeRef>(f.value);
    if (!j.is_string()) fail(f, shown, "not a string");
    const std::string v = j.get<std::string>();
    const auto at = std::find(f.choices.begin(), f.choices.end(), v);
    if (at == f.choices.end()) fail(f, shown);
    m.set(m.member, int(at - f.choices.begin()));
  }
}

// A field's value as JSON: numbers and flags as they are, modes by their word.
json value_json(const ScenarioField& f) {
  if (const auto* m = std::get_if<ModeRef>(&f.value))
    return f.choices[std::size_t(m->get(m->member))];
  json j;
  std::visit(
      [&](auto p) {
        if constexpr (!std::is_same_v<decltype(p), ModeRef>) j = *p;
      },
      f.value);
  return j;
}

ScenarioField* find_field(std::vector<ScenarioField>& fields, const std::string& key) {
  for (auto& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

std::string known_keys(std::vector<ScenarioField>& fields, const std::string& section) {
  std::string r;
  for (auto& f : fields)
    if (section.empty() || f.key.rfind(section + ".", 0) == 0) r += (r.empty() ? "" : ", ") + f.key;
  return r;
}

}  // namespace

namespace {

template <class T>
ScenarioField number(const char* key, const char* doc, T* value, double min, double max,
                     bool min_exclusive = false) {
  ScenarioField f;
  f.key = key;
  f.doc = doc;
  f.value = value;
  f.min = min;
  f.max = max;
  f.min_exclusive = min_exclusive;
  return f;
}

ScenarioField flag(const char* key, const char* doc, bool* value) {
  ScenarioField f;
  f.key = key;
  f.doc = doc;
  f.value = value;
  return f;
}

// A mode key: its words come from the mode's own table (sim/scenario/modes.h).
template <class Mode>
ScenarioField choice(const char* key, const char* doc, Mode* value) {
  ScenarioField f;
  f.key = key;
  f.doc = doc;
  f.value = ModeRef{value, [](const void* m) { return int(*static_cast<const Mode*>(m)); },
                    [](void* m, int index) { *static_cast<Mode*>(m) = Mode(index); }};
  for (std::string_view name : ModeNames<Mode>::names) f.choices.emplace_back(name);
  return f;
}

}  // namespace

std::vector<ScenarioField> scenario_fields(Scenario& s) {
  // Limits keep meshes addressable with 32-bit node indices and numbers physical.
  return {
      choice("mesh.kind", "element layout: boxes of five tetrahedra, or triangular prisms of three",
             &s.mesh.kind),
      number("mesh.nx", "nodes along x (periodic; even, a multiple of 3 for hex)", &s.mesh.nx, 4,
             4096),
      number("mesh.ny", "nodes (rows for hex) along y (periodic, even)", &s.mesh.ny, 4, 4096),
      number("mesh.nz", "node layers through the thickness; h = (nz-1) a", &s.mesh.nz, 2, 1024),
      number("mesh.a", "lattice spacing (vertical; in-plane too unless a side is set)", &s.mesh.a,
             1e-6, 1e6),
      number("mesh.side_x", "periodic box along x in units of h (0: nx a)", &s.mesh.side_x, 0, 1e4),
      number("mesh.side_y", "periodic box along y in units of h (0: ny a; hex: ny a sqrt(3)/2)",
             &s.mesh.side_y, 0, 1e4),
      number("material.mu", "shear modulus", &s.material.mu, 0, 1e9, true),
      number("material.K", "bulk modulus", &s.material.K, 0, 1e9, true),
      number("material.eta", "elemental viscosity", &s.material.eta, 0, 1e9),
      number("load.lambda_x", "lateral stretch along x", &s.load.lambda_x, 0.1, 4),
      number("load.lambda_y", "lateral stretch along y", &s.load.lambda_y, 0.1, 4),
      choice(
          "dynamics.integrator",
          "energy minimiser: the supplement's damped dynamics, FIRE 2.0 (ignores gamma), or Newton "
          "(each step one Newton iteration on the energy at fixed stretch)",
          &s.dynamics.integrator),
      choice("dynamics.kernel",
             "force pass of the steps: double-precision reference, the single-precision lattice "
             "kernel (cubes or prisms; energies stay double), or auto (fast where it applies)",
             &s.dynamics.kernel),
      number("dynamics.dt_factor", "time step in units of 0.1 a / sqrt(K)", &s.dynamics.dt_factor,
             0, 10, true),
      number("dynamics.gamma", "damping in units of node mass per unit time", &s.dynamics.gamma, 0,
             1e6),
      number("perturbation.amplitude",
             "largest random vertical surface displacement, in units of a",
             &s.perturbation.amplitude, 0, 1),
      number("perturbation.seed", "seed of the random perturbation", &s.perturbation.seed, 0,
             9.007199254740992e15),
      flag("contact.enabled", "self-avoidance of the free surface", &s.contact.enabled),
      number("contact.range", "contact range d_c in units of a", &s.contact.range, 0, 1, true),
      choice("protocol.kind",
             "what the run does: fixed steps, relax to tolerance, a quasistatic ramp, a "
             "load/unload cycle, "
             "or press and release the mold",
             &s.protocol.kind),
      number("protocol.tolerance", "a stage is relaxed once the largest nodal force is below this",
             &s.protocol.tolerance, 0, 1e9, true),
      number("protocol.max_steps", "step cap of each relaxation stage", &s.protocol.max_steps, 1,
             1e12),
      number("protocol.target", "final lambda_x of a ramp or cycle", &s.protocol.target, 0.1, 4),
      number("protocol.turn", "lambda_x where a cycle turns from loading to unloading",
             &s.protocol.turn, 0.1, 4),
      number("protocol.increment", "change of lambda_x per ramp stage", &s.protocol.increment, 0, 1,
             true),
      number("protocol.strain_ratio", "eps_y/eps_x held by a ramp or cycle (1 isotropic)",
             &s.protocol.strain_ratio, 0, 1),
      number("protocol.hold_steps",
             "least steps of the stage where sulci grow from the noise (a ramp's first stage, a "
             "cycle's turn)",
             &s.protocol.hold_steps, 0, 1e12),
      number("protocol.mold_steps", "steps with the mold pressed before release",
             &s.protocol.mold_steps, 0, 1e12),
      choice("protocol.release_integrator",
             "minimiser of a mold protocol's release stage: dynamics.integrator (same), or "
             "damped, fire or newton (then protocol.max_steps counts its iterations)",
             &s.protocol.release_integrator),
      choice("mold.pattern",
             "ordered pattern the mold imprints: square lattice of I's or hexagonal lattice of Y's",
             &s.mold.pattern),
      number("mold.spacing", "unit-cell side in units of h (0: the box is one unit cell)",
             &s.mold.spacing, 0, 1e4),
      number("mold.depth", "ridge depth in units of h", &s.mold.depth, 0, 0.8),
      number("mold.width", "ridge half-width at the surface in units of a", &s.mold.width, 0, 100,
             true),
      number("mold.arm",
             "I half-length or Y arm length as a fraction of the way to the neighbouring feature "
             "(square: a_s/2; hex: a_h/sqrt(3))",
             &s.mold.arm, 0, 0.9, true),
      number("mold.stiffness", "stamp penalty stiffness in units of K a", &s.mold.stiffness, 0, 1e3,
             true),
      number("run.steps", "the most steps a run takes, whatever its protocol", &s.run.steps, 0,
             1e12),
      number("run.tolerance", "stop once the largest nodal force is below this (0: never)",
             &s.run.tolerance, 0, 1e9),
      number("output.every", "steps between rows of energy.csv", &s.output.every, 1, 1e12),
      number("output.checkpoint_every",
             "steps between periodic checkpoints, with the tables flushed (0: none)",
             &s.output.checkpoint_every, 0, 1e12),
      number("output.checkpoint_seconds", "wall seconds between periodic checkpoints (0: none)",
             &s.output.checkpoint_seconds, 0, 1e9),
      flag("output.stage_states",
           "also write DIR/stages/stage_NNNNNN.ckpt, the state at the end of each protocol stage "
           "(NNNNNN the stage column of protocol.csv; a start for sulci run --from)",
           &s.output.stage_states),
  };
}

void validate(const Scenario& s_in) {
  Scenario s = s_in;
  for (auto& f : scenario_fields(s)) {
    if (auto* p = std::get_if<std::int64_t*>(&f.value))
      check_range(f, double(**p), std::to_string(**p));
    if (auto* d = std::get_if<double*>(&f.value)) check_range(f, **d, format_number(**d));
    if (auto* m = std::get_if<ModeRef>(&f.value)) {
      const int index = m->get(m->member);
      if (index < 0 || std::size_t(index) >= f.choices.size()) fail(f, std::to_string(index));
    }
  }
  if (s.protocol.release_integrator != StageIntegrator::kSame &&
      s.protocol.kind != ProtocolKind::kMold)
    throw ScenarioError("protocol.release_integrator = \"" +
                        mode_name(s.protocol.release_integrator) +
                        "\" applies to a mold protocol's release only; allowed: \"same\" unless "
                        "protocol.kind = \"mold\"");
  const bool hex = s.mesh.kind == MeshKind::kHex;
  // A set side stretches the lattice in-plane: elements far from cubes are
  // not a resolution of the layer, so the spacing stays within 0.2 a to 5 a.
  for (const auto& [key, side, n] : {std::tuple{"mesh.side_x", s.mesh.side_x, s.mesh.nx},
                                     std::tuple{"mesh.side_y", s.mesh.side_y, s.mesh.ny}}) {
    if (side == 0.0) continue;
    const double h = double(s.mesh.nz - 1), lo = 0.2 * double(n) / h, hi = 5.0 * double(n) / h;
    if (side < lo || side > hi)
      throw ScenarioError(std::string(key) + " = " + format_number(side) +
                          " is invalid for this mesh: it makes an in-plane spacing of " +
                          format_number(side * h / double(n)) + " a; allowed: 0 (n a), or " +
                          format_number(lo) + " to " + format_number(hi) +
                          " (spacings of 0.2 a to 5 a)");
  }
  for (const auto& [key, n] : {std::pair{"mesh.nx", s.mesh.nx}, std::pair{"mesh.ny", s.mesh.ny}}) {
    if (n % 2 && !(hex && std::string(key) == "mesh.nx"))
      throw ScenarioError(
          std::string(key) + " = " + std::to_string(n) + " is invalid: must be even (" +
          (hex ? "offset rows" : "the reflected 5-tetrahedron split") +
          " must close across the periodic seam); allowed: an even integer in [4, 4096]");
  }
  if (hex && (s.mesh.nx % 3 || s.mesh.nx < 6))
    throw ScenarioError(
        "mesh.nx = " + std::to_string(s.mesh.nx) +
        " is invalid for mesh.kind \"hex\": the three-colouring of the prism split must close "
        "across the seam; allowed: a multiple of 3 in [6, 4095]");
  if (s.protocol.kind == ProtocolKind::kMold && s.mold.pattern == MoldPattern::kNone)
    throw ScenarioError(
        "protocol.kind = \"mold\" needs a mold: set mold.pattern to \"square\" or \"hex\"");
  const double nodes = double(s.mesh.nx) * double(s.mesh.ny) * double(s.mesh.nz);
  if (nodes > 2.0e8)
    throw ScenarioError("mesh.nx * mesh.ny * mesh.nz = " + format_number(nodes) +
                        " nodes is invalid: allowed at most 2e8 nodes");
}

Scenario parse_scenario(const std::string& json_text, const std::string& origin) {
  json root;
  try {
    root = parse_json_without_repeated_keys<json>(json_text, origin);
  } catch (const json::exception& e) {
    // Syntax errors and numbers beyond double range alike.
    throw ScenarioError(origin + " is not valid JSON: " + e.what());
  }
  if (!root.is_object())
    throw ScenarioError(origin + ": the top level must be a JSON object of sections");
  Scenario s;
  auto fields = scenario_fields(s);
  for (auto& [section, body] : root.items()) {
    if (section.empty() || known_keys(fields, section).empty())
      throw ScenarioError(origin + ": unknown section \"" + section +
                          "\"; known sections: mesh, material, load, dynamics, perturbation, "
                          "contact, protocol, mold, run, output");
    if (!body.is_object())
      throw ScenarioError(origin + ": section \"" + section + "\" must be an object");
    for (auto& [name, value] : body.items()) {
      ScenarioField* f = find_field(fields, section + "." + name);
      if (!f)
        throw ScenarioError(origin + ": unknown key \"" + section + "." + name +
                            "\"; known keys: " + known_keys(fields, section));
      try {
        assign(*f, value);
      } catch (const ScenarioError& e) {
        throw ScenarioError(origin + ": " + e.what());
      }
    }
  }
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    throw ScenarioError(origin + ": " + e.what());
  }
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  std::string text;
  if (!read_whole_file(path, &text))
    throw ScenarioError("cannot open scenario file \"" + path + "\"");
  return parse_scenario(text, path);
}

void assign_override(Scenario& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set \"" + assignment + "\" is invalid: expected section.key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  auto fields = scenario_fields(s);
  ScenarioField* f = find_field(fields, key);
  if (!f)
    throw ScenarioError("--set: unknown key \"" + key +
                        "\"; known keys: " + known_keys(fields, ""));
  json value;
  if (std::holds_alternative<ModeRef>(f->value)) {
    value = text;
  } else {
    // Numbers are parsed as JSON so "7.5" for an integer key is refused, and
    // words such as nan or inf are refused as not finite.
    try {
      value = json::parse(text);
    } catch (const json::exception&) {
      fail(*f, "\"" + text + "\"",
           std::holds_alternative<bool*>(f->value) ? "not true or false" : "not a finite number");
    }
  }
  assign(*f, value);
}

void assign_json_value(Scenario& s, const std::string& key, const std::string& json_value) {
  auto fields = scenario_fields(s);
  ScenarioField* f = find_field(fields, key);
  if (!f) throw ScenarioError("unknown key \"" + key + "\"; known keys: " + known_keys(fields, ""));
  json value;
  try {
    value = json::parse(json_value);
  } catch (const json::exception&) {
    fail(*f, json_value, "not a JSON value");
  }
  assign(*f, value);
}

void apply_override(Scenario& s, const std::string& assignment) {
  assign_override(s, assignment);
  validate(s);
}

void apply_overrides(Scenario& s, const std::vector<std::string>& assignments) {
  // Every value first, then the checks that span keys: the order of the
  // assignments never decides whether the whole is accepted.
  std::vector<std::string> keys;
  for (const std::string& a : assignments) {
    const std::string key = a.substr(0, a.find('='));
    if (std::find(keys.begin(), keys.end(), key) != keys.end())
      throw ScenarioError("--set " + key + " is given twice; allowed: each key once");
    keys.push_back(key);
    assign_override(s, a);
  }
  validate(s);
}

std::string to_json(const Scenario& s_in) {
  Scenario s = s_in;
  json root = json::object();
  for (auto& f : scenario_fields(s)) {
    const auto dot = f.key.find('.');
    json& slot = root[f.key.substr(0, dot)][f.key.substr(dot + 1)];
    slot = value_json(f);
  }
  return root.dump(2) + "\n";
}

std::string scenario_key_help() {
  Scenario s;
  std::ostringstream out;
  for (auto& f : scenario_fields(s)) {
    const json v = value_json(f);
    const std::string def = v.is_number() ? format_number(v.get<double>()) : v.dump();
    out << "  " << f.key << " (default " << def << "): " << f.doc << "; " << range_text(f) << "\n";
  }
  return out.str();
}

double estimated_memory_bytes(const Scenario& s) {
  // Peak resident memory measured on this build (sulci run, 20 steps and
  // the final checkpoint; rect and hex meshes from 1.6e5 to 4e6
  // tetrahedra, fitted to within 5 %): the program itself, the work of the
  // force passes and the nodes' arrays per tetrahedron, and the contact
  // lists and grids per surface node.
  const double cells = double(s.mesh.nx) * double(s.mesh.ny) * double(s.mesh.nz - 1);
  const double tets = (s.mesh.kind == MeshKind::kHex ? 6.0 : 5.0) * cells;
  const double surface = s.contact.enabled ? double(s.mesh.nx) * double(s.mesh.ny) : 0.0;
  // Newton keeps three block matrices (exact, preconditioner, projected)
  // and its multigrid levels per free node: 4.5 to 4.6 kB measured on
  // 48 x 48 x 13 and 96 x 96 x 25.
  const double newton = s.dynamics.integrator == Integrator::kNewton
                            ? 4600.0 * double(s.mesh.nx) * double(s.mesh.ny) * double(s.mesh.nz - 1)
                            : 0.0;
  return 54.0e6 + 66.7 * tets + 2448.0 * surface + newton;
}

}  // namespace sulci

namespace sulci {

void check_memory_fits(const Scenario& s, double available_bytes) {
  const double need = estimated_memory_bytes(s);
  if (need > available_bytes)
    throw ScenarioError("mesh " + std::to_string(s.mesh.nx) + " x " + std::to_string(s.mesh.ny) +
                        " x " + std::to_string(s.mesh.nz) + " needs about " +
                        format_number(need / 1e9) + " GB of memory but " +
                        format_number(available_bytes / 1e9) +
                        " GB are available; choose a smaller mesh");
}

double physical_memory_bytes() {
  return double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
}

double available_memory_bytes() {
  // MemAvailable: what can be had without swapping, page cache included.
  std::string text;
  if (read_whole_file("/proc/meminfo", &text)) {
    const auto at = text.find("MemAvailable:");
    if (at != std::string::npos) {
      const double kb = std::strtod(text.c_str() + at + 13, nullptr);
      if (kb > 0.0) return kb * 1024.0;
    }
  }
  return double(sysconf(_SC_AVPHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
}

}  // namespace sulci
