#pragma once
/// @file diagnostics.h
/// Figures of a simulated state: what energy.csv's rows, protocol.csv's
/// stages and the window's status lines report.

#include <cstdint>

namespace sulci {

/// Sulci on the surface by kind (sim/analysis/sulcus_analysis.h counts them).
struct SulcusCounts {
  int I = 0;          ///< lines without junction
  int Y = 0;          ///< triple junctions on trees
  int networks = 0;   ///< connected components with cycles
  int junctions = 0;  ///< all junctions, networks included
};

/// Figures of the current state. Simulation::diagnostics() fills the
/// mechanical ones; the sulcus counts come from measure_state()
/// (sim/analysis/sulcus_analysis.h), which also counts the sulci.
struct Diagnostics {
  std::int64_t step = 0;
  double time = 0.0;
  double lambda_x = 1.0, lambda_y = 1.0;
  double energy = 0.0;      ///< elastic energy U
  double energy_ref = 0.0;  ///< U_ref of the homogeneous state at the same stretches
  double kinetic = 0.0;
  double residual = 0.0;      ///< largest nodal force magnitude on a free node
  std::int64_t inverted = 0;  ///< elements with J <= 0
  double contact_energy = 0.0;
  std::int64_t contacts = 0;    ///< surface pairs closer than the contact range
  double dt = 0.0;              ///< current time step
  std::int64_t recoveries = 0;  ///< faults recovered from by rollback in the whole run
  double mold_energy = 0.0;     ///< stamp penalty energy while the mold is pressed
  SulcusCounts sulci;           ///< zero unless measured by measure_state()
};

}  // namespace sulci
