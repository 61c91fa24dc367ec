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

#include "sim/scenario/modes.h"

namespace sulci {

/// An invalid scenario: the message names the key, the value and the allowed range.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MeshSpec {
  MeshKind kind =
      MeshKind::kRect;  ///< rect: boxes of five tetrahedra; hex: triangular prisms of three
  std::int64_t nx = 96, ny = 96, nz = 13;
  double a = 1.0;       ///< vertical lattice spacing; h = (nz - 1) a
  double side_x = 0.0;  ///< periodic box along x in units of h (0: nx a)
  double side_y = 0.0;  ///< along y in units of h (0: ny a, or ny a sqrt(3)/2 for "hex")
  bool operator==(const MeshSpec&) const = default;
};

struct MaterialSpec {
  double mu = 1.0;   ///< shear modulus (the unit of stress)
  double K = 30.0;   ///< bulk modulus
  double eta = 0.0;  ///< elemental viscosity of sigma_eta = eta D
};

/// Where a run starts: the stretch of its first state. The simulation's
/// state owns the stretch from then on (DynamicState).
struct LoadSpec {
  double lambda_x = 0.54;
  double lambda_y = 0.54;
};

struct DynamicsSpec {
  Integrator integrator =
      Integrator::kDamped;  ///< the supplement's damped dynamics, FIRE 2.0 or Newton
  /// "reference": the double-precision element loop; "fast": the
  /// single-precision lattice kernel for the steps (rect or hex mesh, with or without viscosity);
  /// "auto" (the default): "fast" where it applies, else "reference". The
  /// reference pass is for checking the fast one.
  ForceKernel kernel = ForceKernel::kAuto;
  double dt_factor = 1.0;  ///< dt = dt_factor * 0.1 a / sqrt(K)
  double gamma = 1.0;      ///< damping gamma in units of the node mass m = a^3 (per unit time)
};

struct PerturbationSpec {
  double amplitude = 1e-3;  ///< largest vertical displacement of surface nodes, in units of a
  std::int64_t seed = 1;
};

struct RunSpec {
  std::int64_t steps = 6000;  ///< the most steps a run takes, whatever its protocol
  double tolerance = 0.0;     ///< stop once the force residual is below it (0: never)
};

struct ContactSpec {
  bool enabled = true;       ///< self-avoidance of the free surface
  double range = 1.0 / 3.0;  ///< contact range d_c in units of a
};

/// The paper's protocols (sim/protocol/protocol_runner.h runs them).
struct ProtocolSpec {
  /// "steps": run.steps steps at fixed stretch; "relax": until the residual
  /// is below tolerance; "ramp": quasistatic increments of lambda_x to
  /// target; "cycle": load to turn, then unload to target; "mold": press the
  /// mold, release it, relax.
  ProtocolKind kind = ProtocolKind::kSteps;
  double tolerance = 1e-3;        ///< a stage is relaxed once the largest nodal force is below this
  std::int64_t max_steps = 2000;  ///< step cap of each relaxation stage
  double target = 0.75;           ///< final lambda_x of a ramp or cycle
  double turn = 0.54;             ///< lambda_x where a cycle turns from loading to unloading
  double increment = 0.005;       ///< change of lambda_x per ramp stage
  double strain_ratio = 1.0;      ///< eps_y / eps_x held during a ramp or cycle
  std::int64_t mold_steps = 1500;  ///< steps with the mold pressed before it is released
  /// The minimiser of a mold protocol's release stage ("same": dynamics.integrator). Newton
  /// relaxes a released pattern to a tolerance the first-order methods do not reach.
  StageIntegrator release_integrator = StageIntegrator::kSame;
  /// Least steps of the stage where sulci must grow from the noise: the
  /// first stage of a ramp, the turn of a cycle.
  std::int64_t hold_steps = 0;
};

/// The mold: a rigid stamp whose ridges, along the lines of an ordered
/// sulcus pattern, press into the surface (sim/contact/mold_stamp.h).
struct MoldSpec {
  MoldPattern pattern =
      MoldPattern::kNone;  ///< none, square (I's of alternating orientation), hex (Y's)
  double spacing = 0.0;    ///< unit-cell side in units of h (0: the box is one unit cell)
  double depth = 0.6;      ///< ridge depth in units of h
  double width = 2.0;      ///< ridge half-width at the surface in units of a
  /// I half-length or Y arm length as a fraction of the distance to where
  /// neighbouring features meet (square: a_s / 2; hex: a_h / sqrt 3).
  double arm = 0.5;
  double stiffness = 1.0;  ///< stamp penalty in units of K a
};

struct OutputSpec {
  std::int64_t every = 100;  ///< steps between rows of energy.csv
  /// Steps between periodic checkpoints (0: none; the final one is always written).
  std::int64_t checkpoint_every = 1000;
  /// Wall seconds between periodic checkpoints (0: none).
  double checkpoint_seconds = 60.0;
  /// Also keep the state at the end of each protocol stage, as
  /// DIR/stages/stage_NNNNNN.ckpt, NNNNNN protocol.csv's stage column (a
  /// start for `sulci run --from`).
  bool stage_states = false;
};

/// The whole scenario.
struct Scenario {
  MeshSpec mesh;
  MaterialSpec material;
  LoadSpec load;
  DynamicsSpec dynamics;
  PerturbationSpec perturbation;
  ContactSpec contact;
  ProtocolSpec protocol;
  MoldSpec mold;
  RunSpec run;
  OutputSpec output;
};

/// A mode member of a scenario (an enum), read and written as its index.
struct ModeRef {
  void* member = nullptr;
  int (*get)(const void* member) = nullptr;
  void (*set)(void* member, int index) = nullptr;
};

/// One scenario key: its dotted name, what it means, and where its value lives.
struct ScenarioField {
  std::string key;  ///< "section.name"
  std::string doc;
  std::variant<std::int64_t*, double*, ModeRef, bool*> value;
  double min = 0.0, max = 0.0;       ///< allowed closed range for numbers
  bool min_exclusive = false;        ///< the lower bound itself is not allowed
  std::vector<std::string> choices;  ///< the words of a mode key, indexed by its value
};

/// The keys of s, bound to its members.
std::vector<ScenarioField> scenario_fields(Scenario& s);

/// Parse a scenario from JSON text; `origin` names the source in errors.
/// Missing keys keep their defaults; unknown keys and invalid values throw.
Scenario parse_scenario(const std::string& json_text, const std::string& origin);

/// Read and parse a scenario file.
Scenario load_scenario_file(const std::string& path);

/// Set "section.key=value" (as given to --set), checking the key and its
/// range but not the checks that span keys (see validate()).
void assign_override(Scenario& s, const std::string& assignment);

/// Set one key from a JSON value's text, of the type a scenario file must
/// hold there ("60" is not the number 60); range checked, not validated.
void assign_json_value(Scenario& s, const std::string& key, const std::string& json_value);

/// Apply "section.key=value" and validate the whole scenario.
void apply_override(Scenario& s, const std::string& assignment);

/// Apply every assignment, then validate once: their order never matters.
void apply_overrides(Scenario& s, const std::vector<std::string>& assignments);

/// Check every key's range and the checks that span keys; throws ScenarioError.
void validate(const Scenario& s);

/// The scenario as JSON text with every key, so a run can be repeated exactly.
std::string to_json(const Scenario& s);

/// A number as the scenario's messages print it (12 significant digits).
std::string format_number(double v);

/// The help text that lists every key with its default and allowed range.
std::string scenario_key_help();

/// Resident memory a run of this scenario needs, in bytes: a fit to
/// measured runs (within 20 %), from the mesh size and contact.
double estimated_memory_bytes(const Scenario& s);

/// Throws ScenarioError, quoting the estimate, when the run needs more than
/// `available_bytes`.
void check_memory_fits(const Scenario& s, double available_bytes);

/// Physical memory of this machine in bytes.
double physical_memory_bytes();

/// Memory a new run can have now in bytes (MemAvailable).
double available_memory_bytes();

}  // namespace sulci
