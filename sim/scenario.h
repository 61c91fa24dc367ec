#pragma once
/// @file scenario.h
/// A simulation scenario: plain definition structs with the paper's defaults,
/// read from and written to JSON, validated key by key. Every key is listed
/// once in scenario_fields(), which serves parsing, --set overrides,
/// validation, the help text and writing the file back.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace sulci {

/// An invalid scenario: the message names the key, the value and the allowed range.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MeshSpec {
  std::string kind = "rect";  ///< "rect": cubes split into five tetrahedra
  std::int64_t nx = 96, ny = 96, nz = 13;
  double a = 1.0;
};

struct MaterialSpec {
  double mu = 1.0;   ///< shear modulus (the unit of stress)
  double K = 30.0;   ///< bulk modulus
  double eta = 0.0;  ///< elemental viscosity of sigma_eta = eta D
};

struct LoadSpec {
  double lambda_x = 0.54;
  double lambda_y = 0.54;
};

struct DynamicsSpec {
  std::string integrator = "damped";  ///< "damped" (the supplement's) or "fire" (FIRE 2.0)
  double dt_factor = 1.0;  ///< dt = dt_factor * 0.1 a / sqrt(K)
  double gamma = 1.0;      ///< damping gamma in units of the node mass m = a^3 (per unit time)
};

struct PerturbationSpec {
  double amplitude = 1e-3;  ///< largest vertical displacement of surface nodes, in units of a
  std::int64_t seed = 1;
};

struct RunSpec {
  std::int64_t steps = 6000;
  double tolerance = 0.0;  ///< stop once the force residual is below it (0: never)
};

struct ContactSpec {
  bool enabled = true;        ///< self-avoidance of the free surface
  double range = 1.0 / 3.0;   ///< contact range d_c in units of a
};

struct OutputSpec {
  std::int64_t every = 100;  ///< steps between rows of energy.csv
};

/// The whole scenario.
struct Scenario {
  MeshSpec mesh;
  MaterialSpec material;
  LoadSpec load;
  DynamicsSpec dynamics;
  PerturbationSpec perturbation;
  ContactSpec contact;
  RunSpec run;
  OutputSpec output;
};

/// One scenario key: its dotted name, what it means, and where its value lives.
struct ScenarioField {
  std::string key;  ///< "section.name"
  std::string doc;
  std::variant<std::int64_t*, double*, std::string*, bool*> value;
  double min = 0.0, max = 0.0;  ///< allowed closed range for numbers
  bool min_exclusive = false;   ///< the lower bound itself is not allowed
  std::vector<std::string> choices;  ///< allowed values for text keys
};

/// The keys of s, bound to its members.
std::vector<ScenarioField> scenario_fields(Scenario& s);

/// Parse a scenario from JSON text; `origin` names the source in errors.
/// Missing keys keep their defaults; unknown keys and invalid values throw.
Scenario parse_scenario(const std::string& json_text, const std::string& origin);

/// Read and parse a scenario file.
Scenario load_scenario_file(const std::string& path);

/// Apply "section.key=value" (as given to --set) and re-validate.
void apply_override(Scenario& s, const std::string& assignment);

/// Check every key's range and the checks that span keys; throws ScenarioError.
void validate(const Scenario& s);

/// The scenario as JSON text with every key, so a run can be repeated exactly.
std::string to_json(const Scenario& s);

/// The help text that lists every key with its default and allowed range.
std::string scenario_key_help();

/// Memory a run of this scenario needs, in bytes (an estimate from the mesh size).
double estimated_memory_bytes(const Scenario& s);

/// Throws ScenarioError, quoting the estimate, when the run needs more than
/// `available_bytes`.
void check_memory_fits(const Scenario& s, double available_bytes);

/// Physical memory of this machine in bytes.
double physical_memory_bytes();

}  // namespace sulci
