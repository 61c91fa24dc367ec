#pragma once
/// @file ramp_protocol.h
/// A quasistatic ramp of the stretch: lambda_x moves in fixed increments
/// towards a target, lambda_y = 1 + r (lambda_x - 1) keeps the strain ratio
/// r = eps_y/eps_x, and at each increment the layer relaxes until its
/// residual falls below a tolerance or a step cap is reached.

#include <cstdint>
#include <vector>

namespace sulci {

class Simulation;

struct RampSpec {
  double target_lambda_x = 0.75;
  double increment = 0.005;     ///< size of each lambda_x step (> 0)
  double strain_ratio = 1.0;    ///< eps_y / eps_x; 1 isotropic
  double tolerance = 1e-3;      ///< relaxed once the largest nodal force is below this
  std::int64_t max_steps = 2000;  ///< per increment
};

/// One relaxed (or capped) increment.
struct RampPoint {
  double lambda_x, lambda_y;
  double threshold_measure;  ///< lambda_x sqrt(lambda_y), the paper's measure
  double energy_ratio;       ///< U / U_ref at the end of the increment
  std::int64_t steps;        ///< steps the increment took
  bool relaxed;              ///< false if the step cap ended it
  std::int64_t contacts;
};

class RampProtocol {
 public:
  /// Starts from the simulation's current lambda_x, moving lambda_y onto the
  /// strain-ratio line first (the first point relaxes there). Throws std::invalid_argument
  /// for a non-positive increment, tolerance or cap, or a target outside (0, 4].
  RampProtocol(const RampSpec& spec, Simulation& sim);

  /// Call after each step with its residual. Records a point and moves to the
  /// next stretch when the increment is relaxed; returns true then.
  bool after_step(Simulation& sim, double residual);

  bool done() const { return done_; }
  const std::vector<RampPoint>& points() const { return points_; }
  const RampSpec& spec() const { return spec_; }

 private:
  RampSpec spec_;
  double lambda_x_;
  std::int64_t steps_in_increment_ = 0;
  bool done_ = false;
  std::vector<RampPoint> points_;
};

}  // namespace sulci
