#include "sim/mesh/state_refinement.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/core/periodic.h"

namespace sulci {

MeshSpec refined_mesh_spec(const MeshSpec& mesh, int factor) {
  if (factor < kMinRefineFactor || factor > kMaxRefineFactor)
    throw ScenarioError("--factor = " + std::to_string(factor) +
                        " is invalid: allowed an integer from " + std::to_string(kMinRefineFactor) +
                        " to " + std::to_string(kMaxRefineFactor));
  MeshSpec fine = mesh;
  fine.nx = mesh.nx * factor;
  fine.ny = mesh.ny * factor;
  fine.nz = (mesh.nz - 1) * factor + 1;
  fine.a = mesh.a / factor;
  // side_x and side_y are in units of h = (nz - 1) a, which is unchanged; a
  // side of 0 means nx a (ny a), unchanged too.
  return fine;
}

Scenario refined_scenario(const Scenario& s, int factor, double available_bytes) {
  Scenario fine = s;
  fine.mesh = refined_mesh_spec(s.mesh, factor);
  validate(fine);
  check_memory_fits(fine, available_bytes);
  return fine;
}

namespace {

Eigen::Vector3d node_vector(const std::vector<double>& v, int n) {
  return {v[3 * std::size_t(n)], v[3 * std::size_t(n) + 1], v[3 * std::size_t(n) + 2]};
}

// The coarse elements by the cells of a grid over the periodic box (one
// cell per lattice column and layer) that their reference bounding boxes
// touch, cells wrapped periodically in x and y.
struct ElementGrid {
  int gx = 0, gy = 0, gz = 0;
  double cx = 1.0, cy = 1.0, cz = 1.0;
  std::vector<std::int32_t> start, tets;

  int cell(int ix, int iy, int iz) const { return (iz * gy + iy) * gx + ix; }
  int wrap(int i, int n) const { return ((i % n) + n) % n; }
  int clamp(int i, int n) const { return std::min(std::max(i, 0), n - 1); }

  explicit ElementGrid(const TetMesh& m) {
    gx = m.nx;
    gy = m.ny;
    gz = m.nz - 1;
    cx = m.box_x / gx;
    cy = m.box_y / gy;
    cz = (m.nz - 1) * m.a / gz;
    std::vector<std::array<int, 6>> range(m.tets.size());
    start.assign(std::size_t(gx) * gy * gz + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t t = 0; t < m.tets.size(); ++t) {
        if (pass == 0) {
          Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
          Eigen::Vector3d hi = -lo;
          for (int v = 0; v < 4; ++v) {
            const Eigen::Vector3d p = node_vector(m.rest, m.tets[t].node[std::size_t(v)]) +
                                      image_offset(m, m.tets[t].image, v);
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
          }
          // A point on a cell's face may be looked up in either cell.
          const double e = 1e-9;
          range[t] = {int(std::floor(lo.x() / cx - e)),
                      int(std::floor(hi.x() / cx + e)),
                      int(std::floor(lo.y() / cy - e)),
                      int(std::floor(hi.y() / cy + e)),
                      clamp(int(std::floor(lo.z() / cz - e)), gz),
                      clamp(int(std::floor(hi.z() / cz + e)), gz)};
        }
        const auto& r = range[t];
        for (int iz = r[4]; iz <= r[5]; ++iz)
          for (int iy = r[2]; iy <= r[3]; ++iy)
            for (int ix = r[0]; ix <= r[1]; ++ix) {
              const int c = cell(wrap(ix, gx), wrap(iy, gy), iz);
              if (pass == 0)
                ++start[std::size_t(c) + 1];
              else
                tets[std::size_t(fill[std::size_t(c)]++)] = std::int32_t(t);
            }
      }
      if (pass == 0) {
        for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
        tets.resize(std::size_t(start.back()));
      }
    }
  }
};

}  // namespace

std::vector<double> refine_positions(const TetMesh& coarse, const std::vector<double>& coarse_x,
                                     const TetMesh& fine) {
  const double hc = (coarse.nz - 1) * coarse.a, hf = (fine.nz - 1) * fine.a;
  auto differs = [](double p, double q) { return std::abs(p - q) > 1e-12 * std::abs(p); };
  if (differs(coarse.box_x, fine.box_x) || differs(coarse.box_y, fine.box_y) || differs(hc, hf))
    throw std::invalid_argument("the fine mesh's box (" + std::to_string(fine.box_x) + " x " +
                                std::to_string(fine.box_y) + " x " + std::to_string(hf) +
                                ") differs from the coarse one's (" + std::to_string(coarse.box_x) +
                                " x " + std::to_string(coarse.box_y) + " x " + std::to_string(hc) +
                                ")");
  if (coarse_x.size() != coarse.rest.size())
    throw std::invalid_argument("positions of " + std::to_string(coarse_x.size() / 3) +
                                " nodes for a mesh of " + std::to_string(coarse.num_nodes()));
  const ElementGrid grid(coarse);
  std::vector<Eigen::Matrix3d> shape_inv(coarse.shapes.size());
  for (std::size_t s = 0; s < shape_inv.size(); ++s) shape_inv[s] = coarse.shapes[s].inverse();

  std::vector<double> out(fine.rest.size());
  const int n_fine = fine.num_nodes();
  int lost = -1;
#pragma omp parallel for schedule(static)
  for (int n = 0; n < n_fine; ++n) {
    const Eigen::Vector3d X = node_vector(fine.rest, n);
    // The reference position in the periodic box [0, box) x [0, box).
    Eigen::Vector3d p = X;
    p.x() -= coarse.box_x * std::floor(p.x() / coarse.box_x);
    p.y() -= coarse.box_y * std::floor(p.y() / coarse.box_y);
    const int c = grid.cell(grid.clamp(int(p.x() / grid.cx), grid.gx),
                            grid.clamp(int(p.y() / grid.cy), grid.gy),
                            grid.clamp(int(p.z() / grid.cz), grid.gz));
    // The element that holds p most surely (largest smallest barycentric
    // coordinate): on a shared face either one gives the same field.
    double best = -std::numeric_limits<double>::max();
    std::int32_t best_tet = -1;
    Eigen::Vector4d best_w = Eigen::Vector4d::Zero();
    for (std::int32_t k = grid.start[std::size_t(c)]; k < grid.start[std::size_t(c) + 1]; ++k) {
      const Tet& t = coarse.tets[std::size_t(grid.tets[std::size_t(k)])];
      const Eigen::Vector3d p0 =
          node_vector(coarse.rest, t.node[0]) + image_offset(coarse, t.image, 0);
      // The image of p nearest to the element (elements are far smaller than the box).
      const Eigen::Vector3d centre = p0 + coarse.shapes[t.shape].rowwise().sum() / 4.0;
      const Eigen::Vector3d q =
          p + Eigen::Vector3d(coarse.box_x * nearest_periods(centre.x() - p.x(), coarse.box_x),
                              coarse.box_y * nearest_periods(centre.y() - p.y(), coarse.box_y),
                              0.0);
      const Eigen::Vector3d w = shape_inv[t.shape] * (q - p0);
      const Eigen::Vector4d all(1.0 - w.sum(), w.x(), w.y(), w.z());
      if (all.minCoeff() > best) {
        best = all.minCoeff();
        best_tet = grid.tets[std::size_t(k)];
        best_w = all;
      }
    }
    Eigen::Vector3d x = X;
    if (best_tet < 0 || best < -1e-9) {
#pragma omp critical(refine_lost)
      lost = std::max(lost, n);
    } else {
      // Displacements are periodic: a corner's image offset adds to its
      // deformed and reference positions alike.
      const Tet& t = coarse.tets[std::size_t(best_tet)];
      for (int v = 0; v < 4; ++v) {
        const int node = t.node[std::size_t(v)];
        x += best_w[v] * (node_vector(coarse_x, node) - node_vector(coarse.rest, node));
      }
    }
    for (int d = 0; d < 3; ++d) out[3 * std::size_t(n) + std::size_t(d)] = x[d];
  }
  if (lost >= 0)
    throw std::invalid_argument("fine node " + std::to_string(lost) +
                                " lies in no element of the coarse mesh");
  return out;
}

std::int64_t count_inverted_elements(const TetMesh& m, const double* x) {
  std::int64_t inverted = 0;
  const std::int64_t nt = std::int64_t(m.tets.size());
#pragma omp parallel for schedule(static) reduction(+ : inverted)
  for (std::int64_t e = 0; e < nt; ++e) {
    const Tet& t = m.tets[std::size_t(e)];
    Eigen::Vector3d p[4];
    for (int v = 0; v < 4; ++v)
      p[v] = Eigen::Map<const Eigen::Vector3d>(x + 3 * std::size_t(t.node[std::size_t(v)])) +
             image_offset(m, t.image, v);
    Eigen::Matrix3d ds;
    for (int v = 0; v < 3; ++v) ds.col(v) = p[v + 1] - p[0];
    if (!(ds.determinant() > 0.0)) ++inverted;
  }
  return inverted;
}

}  // namespace sulci
