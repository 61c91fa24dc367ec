#pragma once
/// @file state_mirror.h
/// The figures of a simulation's state measured on a copy: a second
/// Simulation with the same mesh and parameters takes the copied state and
/// measures it, so the one that steps (on its own thread) pays only for the
/// copy. The figures are those measure_state() and make_surface_snapshot()
/// give on the original.

#include <memory>
#include <string>

#include "common/surface_snapshot.h"
#include "sim/dynamics/diagnostics.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

/// Diagnostics with the sulci counted, and the surface with every field.
struct StateFigures {
  Diagnostics diagnostics;
  SurfaceSnapshot surface;
};

/// What a StateMirror needs of a simulation: copied on its owner's thread.
struct StateCopy {
  Scenario scenario;    ///< the simulation's scenario() (its parameters)
  DynamicState state;   ///< its state()
  double mold_top = 0;  ///< its pressed mold's top(); unused without a mold
};

/// Copy what the figures of `sim`'s state need (positions, velocities, parameters).
StateCopy copy_state(const Simulation& sim);

/// Measures copied states. Not thread-safe: one thread uses it at a time.
class StateMirror {
 public:
  /// The figures of the copied state. The mirror is rebuilt when the mesh
  /// changes and takes the parameters when they do. Throws ScenarioError
  /// when the copy is not a valid simulation's.
  StateFigures measure(const StateCopy& copy);

 private:
  std::unique_ptr<Simulation> sim_;
  std::string parameters_;  ///< to_json of the scenario sim_ has taken
};

}  // namespace sulci
