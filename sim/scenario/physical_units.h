#pragma once
/// @file physical_units.h
/// The one place where a scenario's dimensionless settings (in units of a,
/// h, K and the node mass) become lengths, stiffnesses and times of the
/// simulation (mu = 1, lengths in the mesh's own units).

#include "sim/scenario/scenario.h"

namespace sulci {

/// What the simulation uses, derived from a scenario.
struct PhysicalUnits {
  double thickness = 0.0;          ///< h = (nz - 1) a
  double node_mass = 0.0;          ///< m = a^3
  double damping = 0.0;            ///< gamma m
  double time_step = 0.0;          ///< dt_factor 0.1 a / sqrt(K)
  double perturbation = 0.0;       ///< largest surface displacement, amplitude a
  double contact_stiffness = 0.0;  ///< K a^3 (the supplement's K a^2 at a = 1)
  double contact_range = 0.0;      ///< d_c = range a
  double contact_skin = 0.0;       ///< candidate lists' extra distance
  double contact_near_skin = 0.0;  ///< near lists' extra distance
  double mold_cell = 0.0;          ///< unit-cell side spacing h (0: the box)
  double mold_depth = 0.0;         ///< ridge depth depth h
  double mold_width = 0.0;         ///< ridge half-width width a
  double mold_stiffness = 0.0;     ///< stamp penalty stiffness K a
};

/// The scenario's settings in the simulation's units.
PhysicalUnits physical_units(const Scenario& s);

}  // namespace sulci
