#pragma once
/// @file surface_snapshot_builder.h
/// Copies of a simulation's free surface (common/surface_snapshot.h) with
/// every field, for drawing and for the analysis.

#include "common/surface_snapshot.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

/// Copy the surface of a simulation with every field (evaluates the forces
/// once, for the figures and the contact flags, and counts the sulci).
SurfaceSnapshot make_surface_snapshot(Simulation& sim);

/// The same, with diagnostics just computed by sim.diagnostics() or
/// measure_state() (the counts are those of `fresh`).
SurfaceSnapshot make_surface_snapshot(const Simulation& sim, const Diagnostics& fresh);

}  // namespace sulci
