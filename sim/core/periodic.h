#pragma once
/// @file periodic.h
/// Minimum-image arithmetic for the periodic box.

#include <cmath>

namespace sulci {

/// The whole number of periods nearest to offset / period (ties round up).
/// floor() compiles to one instruction where std::round is a library call,
/// and this runs for every contact pair of every step.
inline double nearest_periods(double offset, double period) {
  return std::floor(offset / period + 0.5);
}

}  // namespace sulci
