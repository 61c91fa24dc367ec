#pragma once
/// @file stability_command.h
/// `sulci stability SCENARIO [--ratio R] [--tolerance T]`: where the
/// scenario's flat layer turns linearly unstable on the loading path
/// lambda_y = 1 + R (lambda_x - 1) (sim/analysis/flat_stability.h): the
/// discrete layer's Biot point, printed as one JSON object.

#include <string>
#include <vector>

namespace sulci {

struct StabilityOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;
  double ratio = 1.0;       ///< 1 equibiaxial, 0 plane strain
  double tolerance = 1e-4;  ///< width of the bracket on lambda_x
  int threads = 0;
  std::string wave;  ///< "MX,MY": that wave only (empty: all of the box's)
};

/// Returns 0 done, 2 bad input.
int stability_command(const StabilityOptions& options);

}  // namespace sulci
