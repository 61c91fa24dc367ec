// Sulcus classification on constructed masks with known answers.
#include "sim/analysis/sulcus_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sulci {
namespace {

struct Canvas {
  int nx, ny;
  std::vector<std::uint8_t> v;
  Canvas(int x, int y) : nx(x), ny(y), v(std::size_t(x) * y, 0) {}
  // A band of half-width r along the segment (x0,y0)-(x1,y1), periodic.
  void line(double x0, double y0, double x1, double y1, double r = 1.0) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double best = 1e9;
        for (int sx = -1; sx <= 1; ++sx)
          for (int sy = -1; sy <= 1; ++sy) {
            const double px = i + sx * nx - x0, py = j + sy * ny - y0, ex = x1 - x0, ey = y1 - y0;
            const double t = std::clamp((px * ex + py * ey) / (ex * ex + ey * ey), 0.0, 1.0);
            best = std::min(best, std::hypot(px - t * ex, py - t * ey));
          }
        if (best <= r) v[j * nx + i] = 1;
      }
  }
  void y_shape(double cx, double cy, double arm, double r = 1.0) {
    for (int k = 0; k < 3; ++k) {
      const double a = M_PI / 2 + k * 2 * M_PI / 3;
      line(cx, cy, cx + arm * std::cos(a), cy + arm * std::sin(a), r);
    }
  }
};

TEST(SulcusAnalysis, EmptySurfaceHasNoSulci) {
  const Canvas c(32, 32);
  const SulcusCounts n = analyse_sulci(c.v, c.nx, c.ny).counts;
  EXPECT_EQ(n.I + n.Y + n.networks + n.junctions, 0);
}

TEST(SulcusAnalysis, SingleStraightAndDiagonalIsAreLinesWithoutJunctions) {
  for (double r : {0.8, 1.5}) {
    Canvas c(40, 40);
    c.line(5, 8, 30, 8, r);
    c.line(8, 15, 30, 34, r);
    const SulcusAnalysis a = analyse_sulci(c.v, c.nx, c.ny);
    EXPECT_EQ(a.counts.I, 2) << "r " << r;
    EXPECT_EQ(a.counts.Y, 0) << "r " << r;
    EXPECT_EQ(a.counts.junctions, 0) << "r " << r;
  }
}

TEST(SulcusAnalysis, SingleYHasOneTripleJunction) {
  for (double r : {0.8, 1.5}) {
    Canvas c(40, 40);
    c.y_shape(20, 20, 10, r);
    const SulcusCounts n = analyse_sulci(c.v, c.nx, c.ny).counts;
    EXPECT_EQ(n.Y, 1) << "r " << r;
    EXPECT_EQ(n.I, 0);
    EXPECT_EQ(n.networks, 0);
    EXPECT_EQ(n.junctions, 1);
  }
}

TEST(SulcusAnalysis, SquareLatticeOfIsAndTriangularLatticeOfYsAcrossTheSeam) {
  Canvas sq(48, 48);
  for (int q = 0; q < 4; ++q) {
    const double cx = (q % 2 ? 36 : 12), cy = (q / 2 ? 36 : 12);
    if ((q % 2) == (q / 2))
      sq.line(cx - 8, cy, cx + 8, cy);
    else
      sq.line(cx, cy - 8, cx, cy + 8);
  }
  SulcusCounts n = analyse_sulci(sq.v, sq.nx, sq.ny).counts;
  EXPECT_EQ(n.I, 4);
  EXPECT_EQ(n.Y, 0);
  // Two Y's per cell, one of them cut by the periodic seam.
  Canvas hx(40, 70);
  hx.y_shape(10, 17, 8);
  hx.y_shape(30, 52, 8);
  hx.y_shape(30, 0, 8);  // wraps across y = 0
  n = analyse_sulci(hx.v, hx.nx, hx.ny).counts;
  EXPECT_EQ(n.Y, 3);
  EXPECT_EQ(n.I, 0);
  EXPECT_EQ(n.networks, 0);
}

TEST(SulcusAnalysis, HoneycombIsOneNetworkWithAllItsJunctions) {
  // A honeycomb on a periodic box of 2 x 2 cells of width 24 (height ~41.6 each).
  const double w = 24, s = w / std::sqrt(3.0);  // edge length
  Canvas c(48, 84);
  auto hexagon = [&](double cx, double cy) {
    for (int k = 0; k < 6; ++k) {
      const double a0 = M_PI / 6 + k * M_PI / 3, a1 = a0 + M_PI / 3;
      c.line(cx + s * std::cos(a0), cy + s * std::sin(a0), cx + s * std::cos(a1),
             cy + s * std::sin(a1));
    }
  };
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 2; ++col) {
      hexagon(12 + col * w, 10 + row * 3 * s);
      hexagon(12 + col * w + w / 2, 10 + row * 3 * s + 1.5 * s);
    }
  const SulcusCounts n = analyse_sulci(c.v, c.nx, c.ny).counts;
  EXPECT_EQ(n.networks, 1);
  EXPECT_EQ(n.I, 0);
  EXPECT_EQ(n.Y, 0);
  EXPECT_EQ(n.junctions, 16);  // two per hexagon
}

TEST(SulcusAnalysis, StripesAcrossThePeriodicBoxAreIs) {
  Canvas c(30, 30);
  for (int k = 0; k < 3; ++k) c.line(5 + 10 * k, 0, 5 + 10 * k, 29.5, 1.0);
  const SulcusCounts n = analyse_sulci(c.v, c.nx, c.ny).counts;
  EXPECT_EQ(n.I, 3);
  EXPECT_EQ(n.junctions, 0);
}

}  // namespace
}  // namespace sulci
