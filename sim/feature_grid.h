#pragma once
/// @file feature_grid.h
/// A uniform grid over the periodic box (x, y) and a z range that holds
/// feature ids in every cell their bounding boxes overlap. Features can be
/// moved one by one, so the contact model's candidate search keeps its grid
/// between updates instead of making it again.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sulci {

class FeatureGrid {
 public:
  /// Empty cells about `cell` wide over [0, box_x) x [0, box_y) (periodic)
  /// and [zmin, zmax]; at most a few million cells (taller ones past that).
  void reset(double box_x, double box_y, double zmin, double zmax, double cell);

  /// Whether boxes within [zmin, zmax] of reset() fit (else they would be
  /// lumped into the top or bottom layer: correct, but slow).
  bool covers_z(double lo, double hi) const { return lo >= zmin_ && hi <= zmax_; }

  /// Add or remove feature `id` with box [lo, hi] (remove: the same box it
  /// was inserted with).
  void insert(std::int32_t id, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    cells(lo, hi, [&](std::size_t c) { cell_[c].push_back(id); });
  }
  void remove(std::int32_t id, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    cells(lo, hi, [&](std::size_t i) {
      std::vector<std::int32_t>& c = cell_[i];
      const auto it = std::find(c.begin(), c.end(), id);
      if (it != c.end()) {
        *it = c.back();
        c.pop_back();
      }
    });
  }

  /// Call f(id) for the features of every cell that box [lo, hi] overlaps
  /// (an id may come more than once).
  template <class F>
  void visit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F&& f) const {
    cells(lo, hi, [&](std::size_t c) {
      for (const std::int32_t id : cell_[c]) f(id);
    });
  }

 private:
  // Call f(cell index) for the cells that box [lo, hi] overlaps.
  template <class F>
  void cells(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F&& f) const {
    const long x0 = long(std::floor(lo.x() / cx_)),
               x1 = std::min(long(std::floor(hi.x() / cx_)), x0 + gx_ - 1);
    const long y0 = long(std::floor(lo.y() / cy_)),
               y1 = std::min(long(std::floor(hi.y() / cy_)), y0 + gy_ - 1);
    const long top = gz_ - 1;
    const long z0 = std::clamp(long(std::floor((lo.z() - zmin_) / cz_)), 0L, top);
    const long z1 = std::clamp(long(std::floor((hi.z() - zmin_) / cz_)), 0L, top);
    // Wrapped once per axis: a modulo per visited cell would dominate.
    const int wx0 = wrap(x0, gx_), wy0 = wrap(y0, gy_);
    for (long k = z0; k <= z1; ++k)
      for (int j = wy0, nj = 0; nj <= y1 - y0; ++nj, j = (j + 1 == gy_ ? 0 : j + 1)) {
        const std::size_t row = (std::size_t(k) * std::size_t(gy_) + std::size_t(j)) * gx_;
        for (int i = wx0, ni = 0; ni <= x1 - x0; ++ni, i = (i + 1 == gx_ ? 0 : i + 1))
          f(row + std::size_t(i));
      }
  }
  static int wrap(long i, int n) { return int(((i % n) + n) % n); }

  int gx_ = 1, gy_ = 1, gz_ = 1;
  double cx_ = 1.0, cy_ = 1.0, cz_ = 1.0, zmin_ = 0.0, zmax_ = 0.0;
  std::vector<std::vector<std::int32_t>> cell_;
};

}  // namespace sulci
