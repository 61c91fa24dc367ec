#include "sim/contact/feature_centre_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace {

using sulci::FeatureCentreGrid;

// Features with one to three vertices strewn over a periodic box (and past
// it: nodes drift out of [0, box)), a few stretched ones among them.
std::vector<FeatureCentreGrid::Feature> strewn_features(double box_x, double box_y, int n,
                                                        std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(-0.3 * box_x, 1.3 * box_x),
      uy(-0.3 * box_y, 1.3 * box_y), uz(-2.0, 2.0), unit(-1.0, 1.0);
  std::vector<FeatureCentreGrid::Feature> out;
  for (int i = 0; i < n; ++i) {
    const int corners = 1 + i % 3;
    const double size = i % 37 == 0 ? 2.5 : 0.5;  // every 37th stretched
    const double c[3] = {ux(rng), uy(rng), uz(rng)};
    double v[3][3];
    for (int k = 0; k < corners; ++k)
      for (int d = 0; d < 3; ++d) v[k][d] = c[d] + size * unit(rng);
    FeatureCentreGrid::Feature f;
    double centre[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      double lo = v[0][d], hi = v[0][d];
      for (int k = 0; k < corners; ++k) {
        lo = std::min(lo, v[k][d]);
        hi = std::max(hi, v[k][d]);
        centre[d] += v[k][d] / corners;
      }
      f.lo[d] = float(lo);
      f.hi[d] = float(hi);
      f.center[d] = float(centre[d]);
    }
    double r2 = 0.0;
    for (int k = 0; k < corners; ++k) {
      double s = 0.0;
      for (int d = 0; d < 3; ++d) s += (v[k][d] - centre[d]) * (v[k][d] - centre[d]);
      r2 = std::max(r2, s);
    }
    f.radius = float(std::sqrt(r2));
    // Nodes drawn from a small pool: every pairing of node slots is shared
    // by some two features.
    std::uniform_int_distribution<int> pool(0, n / 25);
    for (int k = 0; k < 3; ++k) {
      f.node[k] = -1;
      auto repeated = [&] {
        return f.node[k] < 0 || (k > 0 && f.node[k] == f.node[0]) ||
               (k > 1 && f.node[k] == f.node[1]);
      };
      while (k < corners && repeated()) f.node[k] = pool(rng);
    }
    out.push_back(f);
  }
  return out;
}

// Whether g's image shifted by (kx, ky) periods meets q within reach by
// ball and box, in double precision.
bool meets(const FeatureCentreGrid::Feature& q, const FeatureCentreGrid::Feature& g, int kx, int ky,
           double box_x, double box_y, double reach) {
  const double shift[3] = {kx * box_x, ky * box_y, 0.0};
  double d2 = 0.0;
  bool box = true;
  for (int d = 0; d < 3; ++d) {
    const double c = double(g.center[d]) + shift[d] - double(q.center[d]);
    d2 += c * c;
    box = box && double(g.lo[d]) + shift[d] <= double(q.hi[d]) + reach &&
          double(g.hi[d]) + shift[d] >= double(q.lo[d]) - reach;
  }
  const double s = double(q.radius) + double(g.radius) + reach;
  return box && d2 < s * s;
}

bool share_a_node(const FeatureCentreGrid::Feature& q, const FeatureCentreGrid::Feature& g) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (q.node[a] >= 0 && q.node[a] == g.node[b]) return true;
  return false;
}

// Every feature that meets the query by a clear margin is found, with the
// periods of its nearest image; nothing found is farther than the reach or
// shares a node: for wide and narrow boxes (one where a query's reach spans
// the whole box), every query in the set.
TEST(FeatureCentreGrid, FindsEveryFeatureWithinReachWithItsNearestImage) {
  std::mt19937 rng(7);
  for (const double box : {23.0, 3.0}) {
    const double box_x = box, box_y = 0.8 * box;
    const std::vector<FeatureCentreGrid::Feature> features =
        strewn_features(box_x, box_y, 600, rng);
    FeatureCentreGrid grid;
    grid.build(box_x, box_y, 1.5, features);
    EXPECT_GT(grid.large_features(), 0u);
    const float reach = 0.7f;
    std::vector<FeatureCentreGrid::NearFeature> met;
    int met_total = 0;
    for (std::size_t qi = 0; qi < features.size(); ++qi) {
      const FeatureCentreGrid::Feature& q = features[qi];
      met.clear();
      grid.near(q, reach, met);
      std::map<int, FeatureCentreGrid::NearFeature> found;
      for (const FeatureCentreGrid::NearFeature& m : met) {
        EXPECT_EQ(found.count(m.id), 0u) << "feature " << m.id << " met twice";
        found[m.id] = m;
      }
      for (std::size_t gi = 0; gi < features.size(); ++gi) {
        const FeatureCentreGrid::Feature& g = features[gi];
        const double dx = double(g.center[0]) - q.center[0], dy = double(g.center[1]) - q.center[1];
        const int kx = -int(std::floor(dx / box_x + 0.5)), ky = -int(std::floor(dy / box_y + 0.5));
        const auto it = found.find(int(gi));
        if (it != found.end()) {
          EXPECT_FALSE(share_a_node(q, g)) << qi << " and " << gi;
          EXPECT_TRUE(meets(q, g, it->second.kx, it->second.ky, box_x, box_y, reach + 1e-4))
              << qi << " and " << gi;
        } else if (!share_a_node(q, g) && meets(q, g, kx, ky, box_x, box_y, reach - 1e-4)) {
          ADD_FAILURE() << "box " << box << ": feature " << gi << " within reach of " << qi
                        << " was not met";
        }
        if (it != found.end() && meets(q, g, kx, ky, box_x, box_y, reach - 1e-4) &&
            2.0 * (reach + q.radius + g.radius) < box_y) {
          // Where the nearest image alone is in reach its periods are those.
          EXPECT_EQ(it->second.kx, kx) << qi << " and " << gi;
          EXPECT_EQ(it->second.ky, ky) << qi << " and " << gi;
        }
        met_total += it != found.end();
      }
    }
    EXPECT_GT(met_total, 200) << "box " << box;
  }
}

}  // namespace
