#include "sim/elastic/cube_kernel.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sulci {

namespace {

// A tetrahedron's vertex as lattice indices, unwrapped across the seam.
std::array<int, 3> unwrapped(const TetMesh& m, const Tet& t, int v) {
  const int n = t.node[std::size_t(v)];
  const int i = n % m.nx, j = (n / m.nx) % m.ny, k = n / (m.nx * m.ny);
  return {i + ((t.image >> (2 * v)) & 1 ? m.nx : 0), j + ((t.image >> (2 * v + 1)) & 1 ? m.ny : 0),
          k};
}

}  // namespace

CubeKernel::CubeKernel(const TetMesh& mesh) : mesh_(mesh) {
  lattice_ = {mesh.nx, mesh.ny, mesh.nz, mesh.dx, mesh.dy, mesh.a};
  const std::size_t batches = std::size_t(mesh.num_batches());
  // Rectangular: one cube of five per batch. Hexagonal: one prism of three.
  const bool cubes = mesh.tets.size() == 5 * batches && mesh.shapes.size() == 10;
  const bool prisms = mesh.tets.size() == 3 * batches && mesh.nx % 3 == 0 && mesh.ny % 2 == 0;
  if (!cubes && !prisms)
    throw std::invalid_argument("the fast pass serves the rectangular and hexagonal lattices only");
  shapes_.stride = cubes ? 2 : 3;
  const int per_batch = cubes ? 5 : 3, tets_per_cell = cubes ? 5 : 6;
  // Each type's prisms (two per cell), known by their corner sets.
  std::array<std::array<int, 2>, CubeShapes::kMaxTypes> prism_sets{};
  for (auto& p : prism_sets) p = {-1, -1};
  std::array<std::array<bool, CubeShapes::kMaxTets>, CubeShapes::kMaxTypes> seen{};
  for (std::size_t b = 0; b < batches; ++b) {
    const Tet* tets = &mesh.tets[per_batch * b];
    // The cell: the lowest lattice corner among the batch's vertices.
    std::array<int, 3> lo{1 << 30, 1 << 30, 1 << 30};
    for (int t = 0; t < per_batch; ++t)
      for (int v = 0; v < 4; ++v) {
        const auto u = unwrapped(mesh, tets[t], v);
        for (int d = 0; d < 3; ++d)
          lo[std::size_t(d)] = std::min(lo[std::size_t(d)], u[std::size_t(d)]);
      }
    int type = 0, slot0 = 0;
    if (cubes) {
      type = (lo[0] + lo[1] + lo[2]) & 1;
    } else {
      const int colour = (((lo[0] - lo[1] / 2 - lo[1]) % 3) + 3) % 3;
      type = 4 * colour + 2 * (lo[1] & 1) + (lo[2] & 1);
      int set = 0;  // bit per corner the prism uses
      for (int t = 0; t < per_batch; ++t)
        for (int v = 0; v < 4; ++v) {
          const auto u = unwrapped(mesh, tets[t], v);
          set |= 1 << ((u[0] - lo[0]) + 2 * (u[1] - lo[1]) + 4 * (u[2] - lo[2]));
        }
      auto& known = prism_sets[std::size_t(type)];
      const int which = known[0] == set ? 0 : known[1] == set ? 1 : known[0] < 0 ? 0 : 1;
      if (known[std::size_t(which)] >= 0 && known[std::size_t(which)] != set)
        throw std::logic_error("a prism cell holds more than two prisms");
      known[std::size_t(which)] = set;
      slot0 = 3 * which;
    }
    for (int t = 0; t < per_batch; ++t) {
      const int slot = slot0 + t;
      for (int v = 0; v < 4; ++v) {
        const auto u = unwrapped(mesh, tets[t], v);
        const int c = (u[0] - lo[0]) + 2 * (u[1] - lo[1]) + 4 * (u[2] - lo[2]);
        if (c < 0 || c > 7)
          throw std::logic_error("a cell's corner lies outside its 2 x 2 x 2 nodes");
        int& dst = shapes_.local[type][slot][v];
        if (!seen[std::size_t(type)][std::size_t(slot)])
          dst = c;
        else if (dst != c)
          throw std::logic_error("cells of one type differ in their split");
      }
      int& shape = shape_of_[std::size_t(type)][std::size_t(slot)];
      if (seen[std::size_t(type)][std::size_t(slot)] && shape != tets[t].shape)
        throw std::logic_error("cells of one type differ in their shapes");
      shape = tets[t].shape;
      seen[std::size_t(type)][std::size_t(slot)] = true;
    }
  }
  const int types = cubes ? 2 : 12;
  for (int type = 0; type < types; ++type)
    for (int slot = 0; slot < tets_per_cell; ++slot)
      if (!seen[std::size_t(type)][std::size_t(slot)])
        throw std::logic_error("a cell type of the lattice has no elements");
  std::memcpy(mesh_local_, shapes_.local, sizeof mesh_local_);
}

namespace {

// The order of a tetrahedron's corners (from `corner`, reference edges the
// columns of `edges` from corner[0]) that makes its edges from the first
// corner run along x, y and z, if there is one; then `lengths` gets those
// edges' signed lengths, and F's columns are the edges over them. The
// deformation gradient is the same for every order.
bool order_along_axes(const Eigen::Matrix3d& edges, int* corner, Eigen::Vector3d* lengths) {
  const Eigen::Vector3d p[4] = {Eigen::Vector3d::Zero(), edges.col(0), edges.col(1), edges.col(2)};
  int order[4] = {0, 1, 2, 3};
  do {
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = p[order[k + 1]] - p[order[0]];
    const double tol = 1e-12 * e.cwiseAbs().maxCoeff();
    bool diagonal = true;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k)
        if (r != k && std::abs(e(r, k)) > tol) diagonal = false;
    if (diagonal) {
      int reordered[4];
      for (int v = 0; v < 4; ++v) reordered[v] = corner[order[v]];
      std::memcpy(corner, reordered, sizeof reordered);
      *lengths = e.diagonal();
      return true;
    }
  } while (std::next_permutation(order, order + 4));
  return false;
}

}  // namespace

void CubeKernel::set_shapes(const GrownShapes& shapes, const NeoHookean& material, double eta) {
  const int types = shapes_.stride == 2 ? 2 : 12, tets = shapes_.stride == 2 ? 5 : 6;
  for (int p = 0; p < types; ++p)
    for (int t = 0; t < tets; ++t) {
      const std::size_t s = std::size_t(shape_of_[std::size_t(p)][std::size_t(t)]);
      // Corners along the axes where the shape allows (a cube's four corner
      // tetrahedra), else the mesh's order.
      int* corner = shapes_.local[p][t];
      std::memcpy(corner, mesh_local_[p][t], 4 * sizeof(int));
      Eigen::Matrix3d dm_inv = shapes.dm_inv[s];
      Eigen::Vector3d lengths;
      shapes_.diagonal[p][t] = order_along_axes(dm_inv.inverse(), corner, &lengths);
      if (shapes_.diagonal[p][t]) dm_inv = lengths.cwiseInverse().asDiagonal();
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) shapes_.dm_inv[p][t][3 * r + k] = float(dm_inv(r, k));
      shapes_.volume[p][t] = float(shapes.volume[s]);
    }
  shapes_.mu = float(material.mu);
  shapes_.K = float(material.K);
  shapes_.eta = float(eta);
}

double CubeKernel::bytes_per_tet() const {
  // Corners come from (i, j, k) and only the cell types' shapes are kept;
  // each of two threads keeps its slab buffers, a few rows of the layer.
  return 2.0 * cube_buffer_bytes(lattice_, shapes_.stride, shapes_.eta > 0.0f) /
         double(mesh_.tets.size());
}

int CubeKernel::diagonal_tets() const {
  int n = 0;
  for (const auto& type : shapes_.diagonal)
    for (bool d : type) n += d ? 1 : 0;
  return n;
}

std::int64_t CubeKernel::add_forces(const double* x, double* f, const double* v) const {
  return add_cube_forces(lattice_, shapes_, x, v, f);
}

std::int64_t CubeKernel::set_forces(const double* x, double* f, const double* v) const {
  return add_cube_forces(lattice_, shapes_, x, v, f, ForceMode::kAssign);
}

}  // namespace sulci
