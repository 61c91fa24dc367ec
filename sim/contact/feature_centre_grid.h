#pragma once
/// @file feature_centre_grid.h
/// Features (each a box and a ball around its centre) binned by their
/// centres in a uniform grid of rows and columns over the periodic box (x,
/// y), all z in each cell, kept in cell order in single-precision columns: a
/// query walks each row of cells it overlaps as one contiguous run and tests
/// every feature of it in vector lanes, and meets each feature once (no marks
/// against repeats). The
/// features larger than most (past the 95th percentile of radii) are kept in
/// a second grid of wider cells, so that a few stretched features do not
/// widen every query. The contact model makes it anew, a counting sort of all
/// features, whenever they move.

#include <cstdint>
#include <vector>

namespace sulci {

class FeatureCentreGrid {
 public:
  /// A feature: the ball around its centre, its box and its nodes (-1 past
  /// the last).
  struct Feature {
    float center[3], radius, lo[3], hi[3];
    std::int32_t node[3];
  };
  /// A feature met by a query, with the whole periods that bring it nearest.
  struct NearFeature {
    NearFeature() {}  // left unset: near() makes room first and writes each one it keeps
    NearFeature(std::int32_t i, std::int16_t x, std::int16_t y) : id(i), kx(x), ky(y) {}
    std::int32_t id;
    std::int16_t kx, ky;
  };
  /// Bin the features (a feature's index is its id). Cells about `cell`
  /// wide over [0, box_x) x [0, box_y) (periodic); all z in each (the
  /// surface is a sheet: layers would mostly be empty).
  void build(double box_x, double box_y, double cell, const std::vector<Feature>& features);

  /// Append to `out` every feature that shares no node with q and whose
  /// nearest periodic image comes within `reach` of q by both bounds: its
  /// ball within reach of q's (|c_i - c_q| < r_i + r_q + reach) and its box
  /// within reach of q's on every axis; in single precision (callers widen
  /// reach by their rounding). Periods are clamped to +-100.
  void near(const Feature& q, float reach, std::vector<NearFeature>& out) const;

  /// Number of features in the grid of wider cells (for tests).
  std::size_t large_features() const { return levels_[1].id.size(); }

 private:
  // One level: features binned by centre in cell order (x fastest, so that
  // a row of cells is one run), as columns, with the largest radius.
  struct Level {
    int gx = 1, gy = 1;
    float cx = 1, cy = 1, largest = 0;
    std::vector<std::uint32_t> start;  ///< per cell, where its features begin (and the end)
    std::vector<float> column[10];     ///< centre xyz, radius, lo xyz, hi xyz
    std::vector<std::int32_t> node[3];
    std::vector<std::int32_t> id;
    void shape(double box_x, double box_y, double cell);
    std::size_t cell_of(const float c[3]) const;
    long column_of(float x) const;
    long row(float y) const;
  };
  struct Query;
  void near(const Level& level, const Query& q, std::vector<NearFeature>& out) const;
  // Test features [begin, end) of `level` against q into o
  // (writing from o[n] on; returns the new n).
  std::size_t test_run(const Level& level, std::size_t begin, std::size_t end, const Query& q,
                       NearFeature* o, std::size_t n) const;

  float box_x_ = 1, box_y_ = 1;
  Level levels_[2];  ///< most features, then the large ones in wider cells
  // Scratch of build(): the radii in order, each feature's cell.
  std::vector<float> sorted_radius_;
  std::vector<std::uint32_t> cell_of_;
};

}  // namespace sulci
