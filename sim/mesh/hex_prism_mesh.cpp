#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/mesh/tet_mesh.h"

namespace sulci {

namespace {

// Three-colouring of the triangular lattice: neighbours always differ, and
// it is periodic when nx is a multiple of 3 and ny is even.
int node_color(int i, int j) {
  return (((i - j / 2 - j) % 3) + 3) % 3;
}

// The two triangles between rows j and j+1 at column i, as (di, dj) corner
// offsets in counter-clockwise order seen from above; rows alternate their
// half-column offset, so the corners depend on the row's parity.
constexpr int kTriangles[2][2][3][2] = {
    {{{0, 0}, {1, 0}, {0, 1}}, {{1, 0}, {1, 1}, {0, 1}}},  // even row: up, down
    {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 1}, {0, 1}}},  // odd row: up, down
};

}  // namespace

TetMesh build_hex_prism_lattice(int nx, int ny, int nz, double a, double box_x, double box_y) {
  if (nx < 6 || nx % 3)
    throw std::invalid_argument(
        "mesh.nx = " + std::to_string(nx) +
        " is invalid for mesh.kind \"hex\": must be a multiple of 3 and at least 6 "
        "(the three-colouring that reflects the prism split must close across the seam)");
  if (ny < 4 || ny % 2)
    throw std::invalid_argument(
        "mesh.ny = " + std::to_string(ny) +
        " is invalid for mesh.kind \"hex\": must be even and at least 4 (offset rows "
        "must close across the periodic seam)");
  if (!(box_x >= 0.0) || !(box_y >= 0.0))
    throw std::invalid_argument("the box sides must be positive");
  TetMesh m = empty_layer_mesh(nx, ny, nz, a, box_x > 0.0 ? box_x : nx * a,
                               box_y > 0.0 ? box_y : ny * a * std::sqrt(3.0) / 2.0);

  m.rest.resize(3 * std::size_t(m.num_nodes()));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = m.node_index(i, j, k);
        m.rest[3 * n + 0] = (i + 0.5 * (j & 1)) * m.dx;
        m.rest[3 * n + 1] = j * m.dy;
        m.rest[3 * n + 2] = k * a;
      }

  // A corner of a prism: its node, whether it wraps in x or y, and where it
  // sits unwrapped.
  struct Corner {
    int node;
    bool wrap_x, wrap_y;
    Eigen::Vector3d position;
  };
  auto corner = [&](int ci, int cj, int ck) {
    Corner c;
    c.wrap_x = ci == nx;
    c.wrap_y = cj == ny;
    c.node = m.node_index(ci % nx, cj % ny, ck);
    c.position = Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * std::size_t(c.node)]) +
                 Eigen::Vector3d(c.wrap_x ? m.box_x : 0.0, c.wrap_y ? m.box_y : 0.0, 0.0);
    return c;
  };
  auto add_tet = [&](const Corner* c) {
    int o[4] = {0, 1, 2, 3};
    Eigen::Matrix3d X;
    for (int v = 0; v < 3; ++v) X.col(v) = c[v + 1].position - c[0].position;
    if (X.determinant() < 0.0) {
      std::swap(o[2], o[3]);
      X.col(1).swap(X.col(2));
    }
    Tet t{};
    t.shape = intern_shape(m, X);
    for (int v = 0; v < 4; ++v) {
      const Corner& cv = c[o[v]];
      t.node[v] = cv.node;
      if (cv.wrap_x) t.image |= std::uint8_t(1u << (2 * v));
      if (cv.wrap_y) t.image |= std::uint8_t(1u << (2 * v + 1));
    }
    m.tets.push_back(t);
  };

  // Colours of prisms: layer parity x up/down x colour of the first corner.
  // Triangles of one kind whose first corners share a colour share no node.
  m.color_start.push_back(0);
  m.batch_start.push_back(0);
  for (int color = 0; color < 12; ++color) {
    const int kz = color / 6, s = (color / 3) % 2, want = color % 3;
    for (int k = kz; k < nz - 1; k += 2)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const auto& tri = kTriangles[j & 1][s];
          if (node_color((i + tri[0][0]) % nx, (j + tri[0][1]) % ny) != want) continue;
          // Corners sorted by node colour; the split runs from lower-colour
          // bottom corners to higher-colour top corners in even layers and
          // the mirror image in odd ones.
          int v[3] = {0, 1, 2};
          std::sort(v, v + 3, [&](int p, int q) {
            return node_color((i + tri[p][0]) % nx, (j + tri[p][1]) % ny) <
                   node_color((i + tri[q][0]) % nx, (j + tri[q][1]) % ny);
          });
          Corner lo[3], hi[3];
          const int kl = (k % 2 == 0) ? k : k + 1, kh = (k % 2 == 0) ? k + 1 : k;
          for (int c = 0; c < 3; ++c) {
            lo[c] = corner(i + tri[v[c]][0], j + tri[v[c]][1], kl);
            hi[c] = corner(i + tri[v[c]][0], j + tri[v[c]][1], kh);
          }
          const Corner t0[4] = {lo[0], lo[1], lo[2], hi[2]};
          const Corner t1[4] = {lo[0], lo[1], hi[1], hi[2]};
          const Corner t2[4] = {lo[0], hi[0], hi[1], hi[2]};
          add_tet(t0);
          add_tet(t1);
          add_tet(t2);
          m.batch_start.push_back(static_cast<std::int32_t>(m.tets.size()));
        }
    m.color_start.push_back(static_cast<std::int32_t>(m.batch_start.size()) - 1);
  }

  // The top face, row by row, counter-clockwise.
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int s = 0; s < 2; ++s) {
        SurfaceTriangle tri{};
        for (int v = 0; v < 3; ++v) {
          const Corner c =
              corner(i + kTriangles[j & 1][s][v][0], j + kTriangles[j & 1][s][v][1], nz - 1);
          tri.node[v] = c.node;
          if (c.wrap_x) tri.image |= std::uint8_t(1u << (2 * v));
          if (c.wrap_y) tri.image |= std::uint8_t(1u << (2 * v + 1));
        }
        m.surface.push_back(tri);
      }
  return m;
}

}  // namespace sulci
