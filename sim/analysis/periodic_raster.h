#pragma once
/// @file periodic_raster.h
/// A periodic raster of bytes over the box (index j * nx + i), with each
/// cell's eight neighbours in cyclic order N, NE, E, SE, S, SW, W, NW (y
/// grows "north"): what the sulcus analysis and its morphology walk.

#include <array>
#include <cstdint>
#include <vector>

namespace sulci {

struct PeriodicRaster {
  int nx, ny;
  std::vector<std::uint8_t> v;
  /// The offsets of the neighbours, in the order neighbours() gives them.
  static constexpr int kDi[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  static constexpr int kDj[8] = {1, 1, 0, -1, -1, -1, 0, 1};

  int at(int i, int j) const { return ((j % ny + ny) % ny) * nx + (i % nx + nx) % nx; }
  std::array<int, 8> neighbours(int c) const {
    const int i = c % nx, j = c / nx;
    std::array<int, 8> out;
    for (int k = 0; k < 8; ++k) out[std::size_t(k)] = at(i + kDi[k], j + kDj[k]);
    return out;
  }
  /// 0 -> 1 transitions around c: the number of separate branches that meet there.
  int crossings(int c) const {
    const auto nb = neighbours(c);
    int a = 0;
    for (std::size_t k = 0; k < 8; ++k)
      a += !v[std::size_t(nb[k])] && v[std::size_t(nb[(k + 1) % 8])];
    return a;
  }
  /// Set neighbours of c.
  int count(int c) const {
    int b = 0;
    for (int n : neighbours(c)) b += v[std::size_t(n)] != 0;
    return b;
  }
};

}  // namespace sulci
