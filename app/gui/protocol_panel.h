#pragma once
/// @file protocol_panel.h
/// The window's protocol and mold controls: a quasistatic ramp, the
/// supplement's load/unload cycle, mold then release, relax; and pressing
/// or lifting a mold by hand. They edit the window scenario's protocol and
/// mold sections in place and queue what the user starts to the simulation
/// thread.

#include "app/gui/sim_worker.h"

namespace sulci {

/// The protocol and mold settings the window starts with when no scenario
/// file gives them: a ramp to 0.67 in steps of 0.005, stages relaxed to
/// 0.02, a cycle turning at 0.54 and holding 4000 steps, a hexagonal mold.
void set_window_protocol_defaults(Scenario& s);

/// The scenario that runs protocol `kind` from `edit` (its own protocol and
/// mold sections) with strain ratio `ratio` (1 when isotropic).
Scenario protocol_scenario(const Scenario& edit, ProtocolKind kind, double ratio);

/// The Relax button's scenario: relax at the current lambda by Newton's
/// method to protocol.tolerance (live stepping keeps its dynamics).
Scenario newton_relax_scenario(const Scenario& edit, double ratio);

/// Draws the controls, editing `edit.protocol` and `edit.mold`, and queues
/// what the user starts; `open_mold` opens the mold section (a mold preset).
void draw_protocol_panel(const GuiSnapshot& snap, Scenario& edit, double ratio,
                         SimulationWorker& worker, float ui_scale, bool open_mold);

}  // namespace sulci
