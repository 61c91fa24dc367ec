#include "sim/feature_grid.h"

namespace sulci {

void FeatureGrid::reset(double box_x, double box_y, double zmin, double zmax, double cell) {
  gx_ = std::max(1, int(box_x / cell));
  gy_ = std::max(1, int(box_y / cell));
  cx_ = box_x / gx_;
  cy_ = box_y / gy_;
  // A runaway node (caught by the simulation's fault check) must not make the
  // grid explode: past a few million cells they grow taller instead.
  const double max_layers = std::max(16.0, 4.0e6 / (double(gx_) * gy_));
  cz_ = std::max(cell, (zmax - zmin) / max_layers);
  gz_ = std::max(1, int((zmax - zmin) / cz_) + 1);
  zmin_ = zmin;
  zmax_ = zmax;
  cell_.resize(std::size_t(gx_) * std::size_t(gy_) * std::size_t(gz_));
  for (auto& c : cell_) c.clear();
}

}  // namespace sulci
