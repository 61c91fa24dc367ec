#pragma once
/// @file protocol_panel.h
/// The window's protocol and mold controls: a quasistatic ramp, the
/// supplement's load/unload cycle, mold then release, relax; and pressing
/// or lifting a mold by hand. They build the scenario's protocol and mold
/// sections and queue them to the simulation thread.

#include <string>

#include "app/gui/sim_worker.h"

namespace sulci {

class ProtocolPanel {
 public:
  /// Draws the controls and queues what the user starts. `edit` is the
  /// window's scenario; ratio is eps_y/eps_x (1 when isotropic).
  void draw(const GuiSnapshot& snap, Scenario& edit, double ratio, SimulationWorker& worker, float ui_scale);

  /// The scenario that runs protocol `kind` ("ramp", "cycle", "mold",
  /// "relax") from `edit` with the panel's settings.
  Scenario protocol_scenario(const Scenario& edit, const std::string& kind, double ratio) const;
  MoldSpec mold_spec(const std::string& pattern) const;

  /// Start from a scenario file's protocol and mold settings.
  void take_settings(const Scenario& s);

  // Settings, also set by the window's script.
  float target = 0.67f, increment = 0.005f, tolerance = 0.02f, turn = 0.54f;
  int max_steps = 2000, hold_steps = 4000, mold_steps = 1500;  ///< hold_steps: a cycle's turn
  int pattern = 1;  ///< 0 square, 1 hex
  float spacing = 0.0f, depth = 0.6f;
};

}  // namespace sulci
