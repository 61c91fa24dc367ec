#include "sim/contact/feature_centre_grid.h"

#include <algorithm>
#include <cmath>

namespace sulci {

namespace {

// Whole cells below coordinate v for cells of width w; non-finite or absurd
// coordinates land in cell 0 (the fault check rolls such states back).
long whole_cells(float v, float w) {
  const double q = std::floor(double(v) / double(w));
  return std::abs(q) < 1e15 ? long(q) : 0L;
}

int wrap(long i, int n) {
  return int(((i % n) + n) % n);
}

constexpr std::uint32_t kLargeBit = 1u << 31;

// Features tested together: one AVX2 vector of floats.
constexpr std::size_t kGroup = 8;

// Columns a quarter as wide as rows: a query's columns are one run of each
// row (no cost per column), so narrow ones trim what each run tests.
constexpr double kColumnShare = 0.25;

}  // namespace

// A query: the feature's centre, box widened by the reach, the reach plus
// its radius, and its nodes (-2 past the last: never a feature's).
struct FeatureCentreGrid::Query {
  float c[3], lo[3], hi[3], reach_plus_r;
  std::int32_t node[3];
};

void FeatureCentreGrid::Level::shape(double box_x, double box_y, double cell) {
  const double column_width = cell * kColumnShare;
  gx = box_x / column_width >= 1.0 ? int(box_x / column_width) : 1;
  gy = box_y / cell >= 1.0 ? int(box_y / cell) : 1;
  // A degenerate box must not make the grid explode.
  gx = std::min(gx, 1 << 12);
  gy = std::min(gy, 1 << 10);
  cx = float(box_x / gx);
  cy = float(box_y / gy);
  largest = 0.0f;
  start.assign(std::size_t(gx) * std::size_t(gy) + 1, 0);
}

long FeatureCentreGrid::Level::column_of(float v) const {
  return whole_cells(v, cx);
}
long FeatureCentreGrid::Level::row(float v) const {
  return whole_cells(v, cy);
}

std::size_t FeatureCentreGrid::Level::cell_of(const float c[3]) const {
  return std::size_t(wrap(row(c[1]), gy)) * std::size_t(gx) +
         std::size_t(wrap(column_of(c[0]), gx));
}

void FeatureCentreGrid::build(double box_x, double box_y, double cell,
                              const std::vector<Feature>& given) {
  const std::size_t n = given.size();
  box_x_ = float(box_x);
  box_y_ = float(box_y);
  // The large features: past the 95th percentile of radii (none of a few),
  // in cells widened by their largest radius.
  float largest = 0.0f;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, given[i].radius);
  float limit = largest;
  if (n >= 100) {
    sorted_radius_.resize(n);
    for (std::size_t i = 0; i < n; ++i) sorted_radius_[i] = given[i].radius;
    const auto at = sorted_radius_.begin() + std::ptrdiff_t(n * 95 / 100);
    std::nth_element(sorted_radius_.begin(), at, sorted_radius_.end());
    limit = *at;
  }
  levels_[0].shape(box_x, box_y, cell);
  levels_[1].shape(box_x, box_y, cell + 2.0 * double(largest));
  // A counting sort of each level's features by cell.
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool large = !(given[i].radius <= limit);
    Level& level = levels_[large];
    level.largest = std::max(level.largest, given[i].radius);
    const std::size_t c = level.cell_of(given[i].center);
    cell_of_[i] = std::uint32_t(c) | (large ? kLargeBit : 0u);
    ++level.start[c + 1];
  }
  for (Level& level : levels_) {
    for (std::size_t c = 1; c < level.start.size(); ++c) level.start[c] += level.start[c - 1];
    // Padded: the last group of a run may read past the end (lanes that
    // are masked out whatever they hold).
    for (std::vector<float>& column : level.column) column.resize(level.start.back() + kGroup);
    for (std::vector<std::int32_t>& node : level.node) node.resize(level.start.back());
    level.id.resize(level.start.back());
  }
  for (std::size_t i = 0; i < n; ++i) {
    Level& level = levels_[(cell_of_[i] & kLargeBit) != 0];
    // start[c] moves on as cell c fills: it ends where cell c + 1 began.
    const std::size_t at = level.start[cell_of_[i] & ~kLargeBit]++;
    const Feature& f = given[i];
    const float values[10] = {f.center[0], f.center[1], f.center[2], f.radius, f.lo[0],
                              f.lo[1],     f.lo[2],     f.hi[0],     f.hi[1],  f.hi[2]};
    for (int k = 0; k < 10; ++k) level.column[k][at] = values[k];
    for (int k = 0; k < 3; ++k) level.node[k][at] = f.node[k];
    level.id[at] = std::int32_t(i);
  }
  // Back to where each cell begins.
  for (Level& level : levels_) {
    for (std::size_t c = level.start.size() - 1; c > 0; --c) level.start[c] = level.start[c - 1];
    level.start[0] = 0;
  }
}

std::size_t FeatureCentreGrid::test_run(const Level& level, std::size_t begin, std::size_t end,
                                        const Query& q, NearFeature* o, std::size_t n) const {
  // Lanes of up to 64 features at a time: each feature's nearest image and
  // both bounds without a branch (every value the lanes read is a local or
  // a column: nothing that the loop writes could alias it, so the compiler
  // keeps them in registers); then the few that pass are checked for a
  // shared node and written out.
  const float box_x = box_x_, box_y = box_y_, inverse_x = 1.0f / box_x, inverse_y = 1.0f / box_y;
  const float cx = q.c[0], cy = q.c[1], cz = q.c[2], reach = q.reach_plus_r;
  const float lo_x = q.lo[0], lo_y = q.lo[1], lo_z = q.lo[2];
  const float hi_x = q.hi[0], hi_y = q.hi[1], hi_z = q.hi[2];
  const float *x = level.column[0].data(), *y = level.column[1].data(), *z = level.column[2].data(),
              *r = level.column[3].data();
  const float *lx = level.column[4].data(), *ly = level.column[5].data(),
              *lz = level.column[6].data(), *hx = level.column[7].data(),
              *hy = level.column[8].data(), *hz = level.column[9].data();
  // Whole groups of kGroup lanes (the columns are padded past their end):
  // a loop of a fixed count that the compiler turns into one vector of each.
  std::int32_t pass[kGroup];
  float periods_x[kGroup], periods_y[kGroup];
  for (std::size_t b = begin; b < end; b += kGroup) {
    for (std::size_t k = 0; k < kGroup; ++k) {
      const std::size_t i = b + k;
      const float px = -std::floor((x[i] - cx) * inverse_x + 0.5f);
      const float py = -std::floor((y[i] - cy) * inverse_y + 0.5f);
      const float sx = px * box_x, sy = py * box_y;
      const float dx = x[i] + sx - cx, dy = y[i] + sy - cy, dz = z[i] - cz;
      const float s = reach + r[i];
      const bool ball = dx * dx + dy * dy + dz * dz < s * s;
      const bool box = (lx[i] + sx <= hi_x) & (hx[i] + sx >= lo_x) & (ly[i] + sy <= hi_y) &
                       (hy[i] + sy >= lo_y) & (lz[i] <= hi_z) & (hz[i] >= lo_z);
      pass[k] = std::int32_t(ball & box);
      periods_x[k] = px;
      periods_y[k] = py;
    }
    unsigned bits = 0;
    for (std::size_t k = 0; k < kGroup; ++k) bits |= unsigned(pass[k]) << k;
    bits &= end - b >= kGroup ? ~0u : (1u << (end - b)) - 1u;
    for (; bits != 0; bits &= bits - 1) {
      const std::size_t k = std::size_t(__builtin_ctz(bits));
      const std::size_t i = b + k;
      const std::int32_t f[3] = {level.node[0][i], level.node[1][i], level.node[2][i]};
      bool shared = false;
      for (const std::int32_t node : f)
        shared = shared || node == q.node[0] || node == q.node[1] || node == q.node[2];
      if (shared) continue;
      o[n++] = NearFeature(level.id[i], std::int16_t(std::clamp(periods_x[k], -100.0f, 100.0f)),
                           std::int16_t(std::clamp(periods_y[k], -100.0f, 100.0f)));
    }
  }
  return n;
}

void FeatureCentreGrid::near(const Level& level, const Query& q,
                             std::vector<NearFeature>& out) const {
  if (level.id.empty()) return;
  // Cells whose features may reach: the centre's cell range widened by the
  // largest radius, at most one period of columns and rows; each row's
  // columns are one run of the level (two where they wrap).
  const float range = q.reach_plus_r + level.largest;
  const float* c = q.c;
  const long x0 = level.column_of(c[0] - range), y0 = level.row(c[1] - range);
  const long nx = std::min(level.column_of(c[0] + range) - x0 + 1, long(level.gx));
  const long ny = std::min(level.row(c[1] + range) - y0 + 1, long(level.gy));
  const long wx0 = wrap(x0, level.gx);
  const long first_run = std::min(long(level.gx) - wx0, nx);
  auto each_run = [&](auto&& run) {
    for (long m = 0, j = wrap(y0, level.gy); m < ny; ++m, j = (j + 1 == level.gy ? 0 : j + 1)) {
      const std::uint32_t* s = level.start.data() + j * level.gx;
      if (s[wx0] != s[wx0 + first_run]) run(s[wx0], s[wx0 + first_run]);
      if (first_run < nx && s[0] != s[nx - first_run]) run(s[0], s[nx - first_run]);
    }
  };
  // Room for every feature of the runs, then the passing ones.
  std::size_t most = 0;
  each_run([&](std::size_t b, std::size_t e) { most += e - b; });
  std::size_t n = out.size();
  out.resize(n + most);
  each_run([&](std::size_t b, std::size_t e) { n = test_run(level, b, e, q, out.data(), n); });
  out.resize(n);
}

void FeatureCentreGrid::near(const Feature& f, float reach, std::vector<NearFeature>& out) const {
  Query q;
  for (int d = 0; d < 3; ++d) {
    q.c[d] = f.center[d];
    q.lo[d] = f.lo[d] - reach;
    q.hi[d] = f.hi[d] + reach;
    q.node[d] = f.node[d] < 0 ? -2 : f.node[d];
  }
  q.reach_plus_r = reach + f.radius;
  for (const Level& level : levels_) near(level, q, out);
}

}  // namespace sulci
