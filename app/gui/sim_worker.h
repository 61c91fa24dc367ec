#pragma once
/// @file sim_worker.h
/// The GUI's simulation thread: it owns the Simulation, applies queued
/// commands between steps, steps in batches, and after each batch hands a
/// copy of the state to the figure thread (app/gui/snapshot_maker.h), which
/// publishes the snapshot of the surface and its figures. Pause, single step and exit
/// are atomics; commands and snapshots are the only other things shared.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "app/command_queue.h"
#include "app/gui/gui_snapshot.h"
#include "app/gui/snapshot_maker.h"
#include "app/snapshot_exchange.h"
#include "common/surface_snapshot.h"
#include "sim/dynamics/diagnostics.h"
#include "sim/dynamics/simulation.h"
#include "sim/protocol/protocol_runner.h"
#include "sim/protocol/run_driver.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// New parameters; a changed mesh restarts the simulation at the current
/// stretch. The state keeps its stretch (the scenario's load is where a run
/// starts).
struct ApplyScenario {
  Scenario scenario;
};
/// Impose new stretches (only the growth is re-derived).
struct SetStretch {
  double lambda_x = 1.0, lambda_y = 1.0;
};
/// New material constants (re-derives what depends on them only).
struct SetMaterial {
  MaterialSpec material;
};
/// New dynamics settings.
struct SetDynamics {
  DynamicsSpec dynamics;
};
/// Start again from the homogeneous state (with the scenario's perturbation).
struct ResetSimulation {
  std::int64_t seed = -1;  ///< >= 0: re-perturb with this seed
};
struct SaveCheckpoint {
  std::string path;
};
struct LoadCheckpoint {
  std::string path;
};
struct SaveScenario {
  std::string path;
};
/// Run a protocol (a ramp, a load/unload cycle, mold then release, relax)
/// from the current state: the scenario's protocol and mold sections say
/// which; its other parameters are applied first.
struct StartProtocol {
  Scenario scenario;
};
struct StopProtocol {};
/// Press a mold onto the layer now, its ridges lowered over
/// kMoldLoweringSteps steps; it stays until ReleaseMold.
struct PressMold {
  MoldSpec mold;
};
struct ReleaseMold {};
using SimCommand = std::variant<ApplyScenario, SetStretch, SetMaterial, SetDynamics,
                                ResetSimulation, SaveCheckpoint, LoadCheckpoint, SaveScenario,
                                StartProtocol, StopProtocol, PressMold, ReleaseMold>;

/// Steps over which a mold pressed from the window lowers its ridges.
inline constexpr int kMoldLoweringSteps = 600;

class SimulationWorker {
 public:
  /// Builds the simulation (throws ScenarioError) and starts the thread.
  explicit SimulationWorker(const Scenario& scenario);
  ~SimulationWorker();  ///< stops and joins

  CommandQueue<SimCommand>& commands() { return commands_; }
  SnapshotExchange<GuiSnapshot>& snapshots() { return snapshots_; }

  /// OpenMP threads for the simulation's parallel loops (applied in its thread).
  void set_threads(int threads) { threads_ = threads; }

  std::atomic<bool> paused{false};
  std::atomic<int> single_steps{0};  ///< steps to take while paused

 private:
  void loop();
  void apply(SimCommand& command);
  /// The next snapshot's job: a copy of the state and the controls' figures.
  SnapshotJob snapshot_job(double steps_per_second);

  std::unique_ptr<Simulation> sim_;
  /// Steps sim_ (rebased whenever sim_ is replaced) and owns the protocol being run.
  RunDriver driver_;
  std::vector<ProtocolPoint> last_points_;
  ProtocolKind protocol_kind_ = ProtocolKind::kSteps;
  /// The dynamics live stepping uses; a protocol run by Newton's method
  /// (the Relax button) gives them back when it ends.
  DynamicsSpec live_dynamics_;
  void end_protocol(const std::string& how);
  std::int64_t scenario_replaced_ = 0;
  std::int64_t commands_applied_ = 0;
  /// scenario_ with its load at the layer's stretch (restarts, saved scenarios).
  Scenario at_current_stretch() const;
  std::int64_t protocols_ended_ = 0;
  int mold_lowering_ = -1;  ///< steps since a window press, while lowering
  Scenario scenario_;
  CommandQueue<SimCommand> commands_;
  SnapshotExchange<GuiSnapshot> snapshots_;
  /// Measures the copied states and publishes the snapshots, off this thread.
  SnapshotMaker maker_{snapshots_};
  bool history_restarts_ = false;  ///< a new simulation since the last snapshot
  std::vector<std::string> messages_;
  std::atomic<bool> exit_{false};
  std::atomic<int> threads_{0};
  std::thread thread_;
};

}  // namespace sulci
