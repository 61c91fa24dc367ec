#pragma once
// Small scenarios shared by the simulation tests.
#include "sim/scenario/scenario.h"

namespace sulci::testing {

/// A small periodic layer at the given stretch with a random surface perturbation.
inline Scenario small_layer(int nx, int ny, int nz, double lambda, double amplitude = 1e-3) {
  Scenario s;
  s.mesh.nx = nx;
  s.mesh.ny = ny;
  s.mesh.nz = nz;
  s.load.lambda_x = s.load.lambda_y = lambda;
  s.perturbation.amplitude = amplitude;
  s.perturbation.seed = 5;
  return s;
}

}  // namespace sulci::testing
