#include "sim/ramp_protocol.h"

#include <cmath>
#include <stdexcept>

#include "sim/simulation.h"

namespace sulci {

RampProtocol::RampProtocol(const RampSpec& spec, Simulation& sim)
    : spec_(spec), lambda_x_(sim.state().lambda_x) {
  if (!(spec.increment > 0.0) || !(spec.tolerance > 0.0) || spec.max_steps < 1)
    throw std::invalid_argument("ramp: increment and tolerance must be > 0 and max_steps >= 1");
  if (!(spec.target_lambda_x > 0.0 && spec.target_lambda_x <= 4.0))
    throw std::invalid_argument("ramp: the target lambda_x must be in (0, 4]");
  if (!std::isfinite(spec.strain_ratio) || spec.strain_ratio < 0.0 || spec.strain_ratio > 1.0)
    throw std::invalid_argument("ramp: the strain ratio eps_y/eps_x must be in [0, 1]");
  sim.set_stretch(lambda_x_, 1.0 + spec.strain_ratio * (lambda_x_ - 1.0));
}

bool RampProtocol::after_step(Simulation& sim, double residual) {
  if (done_) return false;
  ++steps_in_increment_;
  const bool relaxed = residual < spec_.tolerance;
  if (!relaxed && steps_in_increment_ < spec_.max_steps) return false;
  const Diagnostics d = sim.diagnostics();
  points_.push_back({d.lambda_x, d.lambda_y, d.lambda_x * std::sqrt(d.lambda_y), d.energy / d.energy_ref,
                     steps_in_increment_, relaxed, d.contacts});
  steps_in_increment_ = 0;
  const double gap = spec_.target_lambda_x - lambda_x_;
  if (std::abs(gap) < 1e-12) {
    done_ = true;
    return false;
  }
  // Increments of fixed size, the last one landing on the target.
  lambda_x_ = std::abs(gap) <= spec_.increment ? spec_.target_lambda_x : lambda_x_ + std::copysign(spec_.increment, gap);
  sim.set_stretch(lambda_x_, 1.0 + spec_.strain_ratio * (lambda_x_ - 1.0));
  return true;
}

}  // namespace sulci
