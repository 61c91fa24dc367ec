#pragma once
/// @file gui_snapshot.h
/// What the window's drawing thread gets from the simulation: the surface,
/// its figures and the state of the controls, one plain copy per snapshot.

#include <cstdint>
#include <string>
#include <vector>

#include "common/surface_snapshot.h"
#include "sim/dynamics/diagnostics.h"
#include "sim/dynamics/newton_minimizer.h"
#include "sim/protocol/protocol_runner.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// One point of the energy history.
struct HistoryPoint {
  double time, lambda, energy_ratio;
};

/// What the drawing thread gets after each batch.
struct GuiSnapshot {
  SurfaceSnapshot surface;
  Diagnostics diagnostics;
  Scenario scenario;  ///< the parameters in force (its load: where the run started)
  /// Counts the times the worker replaced its scenario by one the window did
  /// not send (a loaded checkpoint): the window then takes it as its own.
  std::int64_t scenario_replaced = 0;
  double steps_per_second = 0;
  std::vector<HistoryPoint> history;
  std::vector<std::string> messages;  ///< errors and notices since the previous snapshot
  bool protocol_running = false;
  ProtocolKind protocol_kind = ProtocolKind::kSteps;  ///< of the current or last protocol
  std::int64_t protocol_stage = 0, protocol_stages = 0;
  std::vector<ProtocolPoint> protocol_points;  ///< of the current or last protocol
  /// A protocol relaxing by Newton's method, and its last iteration.
  bool newton_running = false;
  NewtonReport newton;
  std::int64_t newton_iterations = 0;  ///< in the current stage
  bool mold_pressed = false;
  std::int64_t protocols_ended = 0;  ///< protocols finished or stopped so far
  std::int64_t serial = 0;           ///< counts published snapshots
  /// Commands applied before this snapshot's state (CommandQueue::pushed() counts them in).
  std::int64_t commands_applied = 0;
};

}  // namespace sulci
