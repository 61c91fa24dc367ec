#include "sim/elastic/cube_kernel.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace sulci {

CubeKernel::CubeKernel(const TetMesh& mesh) : mesh_(mesh) {
  lattice_ = {mesh.nx, mesh.ny, mesh.nz, mesh.dx, mesh.dy, mesh.a};
  if (mesh.shapes.size() != 10 || mesh.tets.size() != 5 * std::size_t(mesh.num_batches()))
    throw std::invalid_argument("the cube kernel serves the rectangular lattice only");
  bool seen[2] = {false, false};
  for (int b = 0; b < mesh.num_batches(); ++b) {
    // Unwrapped corner positions relative to the cube's lowest corner.
    Eigen::Vector3d p[5][4], lo = Eigen::Vector3d::Constant(1e300);
    for (int t = 0; t < 5; ++t)
      for (int v = 0; v < 4; ++v) {
        const Tet& tet = mesh.tets[std::size_t(5 * b + t)];
        p[t][v] = Eigen::Map<const Eigen::Vector3d>(&mesh.rest[3 * std::size_t(tet.node[v])]) +
                  image_offset(mesh, tet.image, v);
        lo = lo.cwiseMin(p[t][v]);
      }
    const int parity = mesh.tets[std::size_t(5 * b)].shape / 5;
    for (int t = 0; t < 5; ++t)
      for (int v = 0; v < 4; ++v) {
        const Eigen::Vector3d d = p[t][v] - lo;
        const int c = int(std::lround(d.x() / mesh.dx)) + 2 * int(std::lround(d.y() / mesh.dy)) +
                      4 * int(std::lround(d.z() / mesh.a));
        if (!seen[parity])
          shapes_.local[parity][t][v] = c;
        else if (shapes_.local[parity][t][v] != c)
          throw std::logic_error("cubes of one parity differ in their split");
      }
    seen[parity] = true;
  }
}

void CubeKernel::set_shapes(const GrownShapes& shapes, const NeoHookean& material, double eta) {
  for (int p = 0; p < 2; ++p)
    for (int t = 0; t < 5; ++t) {
      const int s = p * 5 + t;  // build_rect_lattice's shape numbering
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
          shapes_.dm_inv[p][t][3 * r + k] = float(shapes.dm_inv[std::size_t(s)](r, k));
      shapes_.volume[p][t] = float(shapes.volume[std::size_t(s)]);
    }
  shapes_.mu = float(material.mu);
  shapes_.K = float(material.K);
  shapes_.eta = float(eta);
}

double CubeKernel::bytes_per_tet() const {
  // Corners come from (i, j, k) and only the 2 x 5 shapes are kept; each of
  // two threads keeps its slab buffers, a few rows of the layer.
  return 2.0 * cube_buffer_bytes(lattice_, shapes_.eta > 0.0f) / double(mesh_.tets.size());
}

std::int64_t CubeKernel::add_forces(const double* x, double* f, const double* v) const {
  return add_cube_forces(lattice_, shapes_, x, v, f);
}

std::int64_t CubeKernel::set_forces(const double* x, double* f, const double* v) const {
  return add_cube_forces(lattice_, shapes_, x, v, f, ForceMode::kAssign);
}

}  // namespace sulci
