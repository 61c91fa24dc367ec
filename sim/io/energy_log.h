#pragma once
/// @file energy_log.h
/// The rows of energy.csv: one per output step, the diagnostics of the state.

#include <string>

#include "sim/dynamics/simulation.h"
#include "sim/io/step_table.h"

namespace sulci {

class EnergyLog : public StepTable {
 public:
  EnergyLog() : StepTable(header()) {}
  /// The CSV header row (without newline).
  static std::string header();
  /// Format one row (without newline); numbers with 17 significant digits.
  static std::string format_row(const Diagnostics& d);

  void add(const Diagnostics& d) { add_row(format_row(d)); }
};

}  // namespace sulci
