#include "sim/core/homogeneous_state.h"

#include <algorithm>
#include <cmath>

namespace sulci {

namespace {
double sigma_zz(const NeoHookean& m, double lx, double ly, double lz) {
  const Eigen::Matrix3d F = Eigen::Vector3d(lx, ly, lz).asDiagonal();
  return m.cauchy_stress(F)(2, 2);
}
}  // namespace

double vertical_stretch(const NeoHookean& material, double lambda_x, double lambda_y) {
  // sigma_zz -> -inf as lambda_z -> 0 and +inf as lambda_z -> inf; bisect in log space
  // until the bracket stops shrinking, which gives the root to the last bit.
  double lo = std::log(1e-6), hi = std::log(1e6);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    if (sigma_zz(material, lambda_x, lambda_y, std::exp(mid)) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double homogeneous_energy_density(const NeoHookean& material, double lambda_x, double lambda_y) {
  const double lz = vertical_stretch(material, lambda_x, lambda_y);
  const Eigen::Matrix3d F = Eigen::Vector3d(lambda_x, lambda_y, lz).asDiagonal();
  return material.energy_density(F);
}

double homogeneous_compressive_stress(const NeoHookean& material, double lambda_x,
                                      double lambda_y) {
  const double lz = vertical_stretch(material, lambda_x, lambda_y);
  const Eigen::Matrix3d sigma =
      material.cauchy_stress(Eigen::Vector3d(lambda_x, lambda_y, lz).asDiagonal());
  return std::max(0.0, -std::min(sigma(0, 0), sigma(1, 1)));
}

}  // namespace sulci
