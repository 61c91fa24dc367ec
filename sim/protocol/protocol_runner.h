#pragma once
/// @file protocol_runner.h
/// The paper's protocols as a list of stages run one after another on a
/// Simulation: relax at fixed stretch, quasistatic ramps and load/unload
/// cycles holding eps_y/eps_x, and pressing then releasing the mold.
/// Where the run stands (stage, steps in it, mold pressed) lives in the
/// simulation's DynamicState, so checkpoints and fault rollbacks carry it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/dynamics/diagnostics.h"
#include "sim/dynamics/simulation.h"
#include "sim/scenario/scenario.h"

namespace sulci {

class Simulation;

/// One stage of a protocol.
struct ProtocolStage {
  std::string phase;  ///< "hold", "relax", "load", "unload", "mold" or "release"
  double lambda_x = 1.0, lambda_y = 1.0;
  bool mold = false;           ///< the mold is pressed during the stage
  bool fixed = false;          ///< runs exactly `cap` steps instead of until relaxed
  std::int64_t cap = 0;        ///< step cap (or the steps of a fixed stage)
  std::int64_t min_steps = 0;  ///< not relaxed before this many steps (time for sulci to form)
  double tolerance = 0.0;      ///< relaxed once the residual is below it (0: never)
  bool perturb = false;        ///< the scenario's perturbation is added as the stage begins
  /// The stage's own minimiser (a mold release's protocol.release_integrator), if any.
  std::optional<Integrator> integrator = std::nullopt;
};

/// The state at the end of a stage.
struct ProtocolPoint {
  std::int64_t stage = 0;
  std::string phase;
  Diagnostics state;       ///< measured as the stage ended, sulci counted
  std::int64_t steps = 0;  ///< steps the stage took
  bool relaxed = false;    ///< false when the cap ended it
  /// The paper's threshold measure lambda_x sqrt(lambda_y).
  double measure() const;
};

/// The most stages one ramp of a protocol may have.
inline constexpr std::int64_t kMaxProtocolStages = 100000;

/// The stretch lambda_y that keeps eps_y / eps_x = ratio at lambda_x.
double lambda_y_for_ratio(double lambda_x, double ratio);

/// The stages of the scenario's protocol. Throws ScenarioError for a ramp
/// or cycle that goes nowhere.
std::vector<ProtocolStage> protocol_stages(const Scenario& s);

class ProtocolRunner {
 public:
  /// kResume: a fresh simulation (step 0) starts the first stage, from the
  /// homogeneous state of its stretch; one restored from a checkpoint
  /// carries on where it was. kNow: the first stage starts from the current
  /// state (a protocol begun in the window). kGivenPositions: like kResume,
  /// but a fresh simulation keeps the positions it was given (sulci run
  /// --from): the first stage sets its stretch on them, with no reset.
  /// (Its step-0 checkpoint then stands at that stretch, so a resume of it
  /// with kResume finds nothing to reset either.)
  enum class Start { kResume, kNow, kGivenPositions };

  /// With the fast force pass, a stage's relaxation is checked in double
  /// precision at most every this many of its steps.
  static constexpr std::int64_t kConfirmEvery = 16;
  /// How often a stage measures the fast pass's force error, and the share
  /// of its tolerance that error may take before the stage switches to the
  /// reference pass.
  static constexpr std::int64_t kErrorCheckEvery = 256;
  static constexpr double kErrorShare = 0.25;
  /// Tolerances below this many mu a^2 are the ones that may switch.
  static constexpr double kFastTolerance = 1e-4;

  /// Runs sim.scenario()'s protocol.
  explicit ProtocolRunner(Simulation& sim, Start start = Start::kResume);

  /// Call after each step with its residual. Returns true when a stage
  /// ended: its point is points().back() and the next stage has begun.
  bool after_step(Simulation& sim, double residual);

  bool done(const Simulation& sim) const;
  const std::vector<ProtocolStage>& stages() const { return stages_; }
  /// Points of the stages ended since construction (after a rollback, those
  /// of stages that will run again are dropped).
  const std::vector<ProtocolPoint>& points() const { return points_; }

  /// The state as the last stage ended, before the next one began (its
  /// stretch and positions), kept only with output.stage_states; else null.
  const DynamicState* ended_state() const { return ended_state_ ? &*ended_state_ : nullptr; }

  /// protocol.csv's header and rows.
  static std::string csv_header();
  static std::string format_point(const ProtocolPoint& p);

 private:
  void begin_stage(Simulation& sim, std::int64_t stage);
  // Switches the simulation to the stage's own minimiser, if it has one.
  static void use_stage_integrator(Simulation& sim, const ProtocolStage& s);

  std::vector<ProtocolStage> stages_;
  std::vector<ProtocolPoint> points_;
  std::optional<DynamicState> ended_state_;
};

}  // namespace sulci
