#include "sim/mesh/tet_mesh.h"

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace sulci {

namespace {

// Cube corners are numbered c = dx + 2 dy + 4 dz. An "even" cube has its
// central tetrahedron on the odd corners {1,2,4,7} and one tetrahedron at each
// even corner; an "odd" cube is its mirror image. Alternating the two makes
// every shared face carry the same diagonal.
constexpr int kEvenCube[5][4] = {
    {1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}};
constexpr int kOddCube[5][4] = {
    {0, 3, 5, 6}, {1, 0, 3, 5}, {2, 0, 3, 6}, {4, 0, 5, 6}, {7, 3, 5, 6}};
// Top faces (corners 4..7) split along the same diagonal as the tetrahedra.
constexpr int kEvenTop[2][3] = {{4, 5, 7}, {4, 7, 6}};
constexpr int kOddTop[2][3] = {{4, 5, 6}, {5, 7, 6}};

Eigen::Vector3d corner_offset(int c) {
  return {double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)};
}

}  // namespace

std::uint8_t intern_shape(TetMesh& m, const Eigen::Matrix3d& X) {
  for (std::size_t s = 0; s < m.shapes.size(); ++s)
    if ((m.shapes[s] - X).norm() <= 1e-12 * X.norm()) return std::uint8_t(s);
  if (m.shapes.size() >= 255) throw std::logic_error("more than 255 reference shapes");
  m.shapes.push_back(X);
  return std::uint8_t(m.shapes.size() - 1);
}

TetMesh empty_layer_mesh(int nx, int ny, int nz, double a, double box_x, double box_y) {
  if (nz < 2)
    throw std::invalid_argument("mesh.nz must be at least 2 (got " + std::to_string(nz) + ")");
  if (!(a > 0.0)) throw std::invalid_argument("mesh.a must be positive");
  if (!(box_x > 0.0) || !(box_y > 0.0))
    throw std::invalid_argument("the box sides must be positive");
  TetMesh m;
  m.nx = nx;
  m.ny = ny;
  m.nz = nz;
  m.a = a;
  m.box_x = box_x;
  m.box_y = box_y;
  m.dx = box_x / nx;
  m.dy = box_y / ny;
  m.volume = box_x * box_y * (nz - 1) * a;
  return m;
}

TetMesh build_rect_lattice(int nx, int ny, int nz, double a, double box_x, double box_y) {
  if (nx < 4 || ny < 4 || nx % 2 || ny % 2)
    throw std::invalid_argument("mesh.nx and mesh.ny must be even and at least 4 (got " +
                                std::to_string(nx) + " x " + std::to_string(ny) +
                                "): the reflected 5-tetrahedron split must close across the "
                                "periodic seam");
  if (!(box_x >= 0.0) || !(box_y >= 0.0))
    throw std::invalid_argument("the box sides must be positive");
  TetMesh m =
      empty_layer_mesh(nx, ny, nz, a, box_x > 0.0 ? box_x : nx * a, box_y > 0.0 ? box_y : ny * a);
  const Eigen::Vector3d spacing(m.dx, m.dy, a);

  m.rest.resize(3 * std::size_t(m.num_nodes()));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = m.node_index(i, j, k);
        m.rest[3 * n + 0] = i * m.dx;
        m.rest[3 * n + 1] = j * m.dy;
        m.rest[3 * n + 2] = k * a;
      }

  // Ten reference shapes: five per cube parity, vertex order fixed so that
  // every reference volume is positive.
  int order[2][5][4];
  for (int parity = 0; parity < 2; ++parity)
    for (int t = 0; t < 5; ++t) {
      const int* c = parity ? kOddCube[t] : kEvenCube[t];
      int o[4] = {c[0], c[1], c[2], c[3]};
      Eigen::Matrix3d X;
      for (int v = 0; v < 3; ++v)
        X.col(v) = spacing.cwiseProduct(corner_offset(o[v + 1]) - corner_offset(o[0]));
      if (X.determinant() < 0.0) {
        std::swap(o[2], o[3]);
        X.col(1).swap(X.col(2));
      }
      for (int v = 0; v < 4; ++v) order[parity][t][v] = o[v];
      m.shapes.push_back(X);
    }

  // Cubes coloured by the parity of (i, j, k): cubes of one colour share no
  // node because nx and ny are even.
  const int ncz = nz - 1;
  m.color_start.push_back(0);
  m.batch_start.push_back(0);
  for (int color = 0; color < 8; ++color) {
    for (int k = color >> 2; k < ncz; k += 2)
      for (int j = (color >> 1) & 1; j < ny; j += 2)
        for (int i = color & 1; i < nx; i += 2) {
          const int parity = (i + j + k) & 1;
          auto corner = [&](int c, std::uint8_t& image, int v) {
            const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
            if (ci == nx) image |= std::uint8_t(1u << (2 * v));
            if (cj == ny) image |= std::uint8_t(1u << (2 * v + 1));
            return m.node_index(ci % nx, cj % ny, ck);
          };
          for (int t = 0; t < 5; ++t) {
            Tet tet{};
            tet.shape = std::uint8_t(parity * 5 + t);
            for (int v = 0; v < 4; ++v) tet.node[v] = corner(order[parity][t][v], tet.image, v);
            m.tets.push_back(tet);
          }
          m.batch_start.push_back(static_cast<std::int32_t>(m.tets.size()));
          if (k == ncz - 1) {
            for (int s = 0; s < 2; ++s) {
              SurfaceTriangle tri{};
              for (int v = 0; v < 3; ++v)
                tri.node[v] = corner(parity ? kOddTop[s][v] : kEvenTop[s][v], tri.image, v);
              m.surface.push_back(tri);
            }
          }
        }
    m.color_start.push_back(static_cast<std::int32_t>(m.batch_start.size()) - 1);
  }
  return m;
}

}  // namespace sulci
