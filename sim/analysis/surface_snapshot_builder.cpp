#include "sim/analysis/surface_snapshot_builder.h"

#include <Eigen/Dense>
#include <algorithm>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/core/homogeneous_state.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

namespace {

// The block's cut sides and base (SideFaces). Each boundary node gets the
// mean stress and energy density of every element at it: on the periodic
// seam those are the elements on both sides of the cut.
void add_side_faces(const Simulation& sim, SurfaceSnapshot& s) {
  const TetMesh& m = sim.mesh();
  const auto& x = sim.state().x;
  std::vector<int> slot(std::size_t(m.num_nodes()), -1);
  std::vector<int> nodes;
  auto mark = [&](int n) {
    if (slot[std::size_t(n)] < 0) {
      slot[std::size_t(n)] = int(nodes.size());
      nodes.push_back(n);
    }
  };
  for (int k = 0; k < m.nz; ++k) {
    for (int j = 0; j < m.ny; ++j) mark(m.node_index(0, j, k));
    for (int i = 0; i < m.nx; ++i) mark(m.node_index(i, 0, k));
  }
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) mark(m.node_index(i, j, 0));
  std::vector<Eigen::Matrix3d> sigma(nodes.size(), Eigen::Matrix3d::Zero());
  std::vector<double> energy(nodes.size(), 0.0);
  std::vector<int> count(nodes.size(), 0);
  const GrownShapes& shapes = sim.grown_shapes();
  const NeoHookean& mat = sim.material();
  for (const Tet& t : m.tets) {
    bool touches = false;
    for (int v = 0; v < 4; ++v) touches = touches || slot[std::size_t(t.node[v])] >= 0;
    if (!touches) continue;
    const Eigen::Matrix3d F = edge_matrix(m, t, x.data()) * shapes.dm_inv[t.shape];
    if (!(F.determinant() > 0.0)) continue;
    const Eigen::Matrix3d sg = mat.cauchy_stress(F);
    const double w = mat.energy_density(F);
    for (int v = 0; v < 4; ++v)
      if (const int k = slot[std::size_t(t.node[v])]; k >= 0) {
        sigma[std::size_t(k)] += sg;
        energy[std::size_t(k)] += w;
        ++count[std::size_t(k)];
      }
  }
  std::vector<float> stress(nodes.size()), density(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Eigen::Matrix3d avg = sigma[k] / std::max(1, count[k]);
    stress[k] = float(
        std::max(0.0, -Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(avg, Eigen::EigenvaluesOnly)
                           .eigenvalues()[0]));
    density[k] = float(energy[k] / std::max(1, count[k]));
  }
  SideFaces& f = s.sides;
  // A cols x rows grid of nodes, each shifted by a multiple of the box
  // (unwrapped), as two triangles per cell.
  auto add_grid = [&](int cols, int rows, auto node_at) {
    const std::uint32_t first = std::uint32_t(f.vertex_count());
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const auto [n, shift_x, shift_y] = node_at(c, r);
        const std::size_t k = std::size_t(slot[std::size_t(n)]);
        const double z = x[3 * std::size_t(n) + 2];
        f.position.insert(f.position.end(),
                          {float(x[3 * std::size_t(n)] + shift_x * m.box_x),
                           float(x[3 * std::size_t(n) + 1] + shift_y * m.box_y), float(z)});
        f.field[int(SurfaceField::kCompressiveStress)].push_back(stress[k]);
        f.field[int(SurfaceField::kHeight)].push_back(float(z - s.mean_height));
        f.field[int(SurfaceField::kEnergyDensity)].push_back(density[k]);
      }
    for (int r = 0; r + 1 < rows; ++r)
      for (int c = 0; c + 1 < cols; ++c) {
        const auto at = [&](int dc, int dr) {
          return first + std::uint32_t((r + dr) * cols + c + dc);
        };
        f.triangles.insert(f.triangles.end(),
                           {at(0, 0), at(1, 0), at(1, 1), at(0, 0), at(1, 1), at(0, 1)});
      }
  };
  struct At {
    int node, shift_x, shift_y;
  };
  for (int side = 0; side < 2; ++side) {
    // x = 0 and x = box_x: the column i = 0 along y; y = 0 and y = box_y: the row j = 0.
    add_grid(m.ny + 1, m.nz, [&](int j, int k) {
      return At{m.node_index(0, j % m.ny, k), side, j / m.ny};
    });
    add_grid(m.nx + 1, m.nz, [&](int i, int k) {
      return At{m.node_index(i % m.nx, 0, k), i / m.nx, side};
    });
  }
  add_grid(m.nx + 1, m.ny + 1, [&](int i, int j) {
    return At{m.node_index(i % m.nx, j % m.ny, 0), i / m.nx, j / m.ny};
  });
}

}  // namespace

SurfaceSnapshot make_surface_snapshot(Simulation& sim) {
  // Diagnostics first: the force evaluation also refreshes the contact flags;
  // with the sulcus counts, which the caption shows.
  const Diagnostics d = measure_state(sim);
  return make_surface_snapshot(sim, d);
}

SurfaceSnapshot make_surface_snapshot(const Simulation& sim, const Diagnostics& d) {
  const TetMesh& m = sim.mesh();
  const auto& x = sim.state().x;
  SurfaceSnapshot s;
  s.nx = m.nx;
  s.ny = m.ny;
  s.box_x = float(m.box_x);
  s.box_y = float(m.box_y);
  const int gx = m.nx + 1, gy = m.ny + 1;
  const int s0 = m.first_surface_node();
  s.position.resize(3 * std::size_t(gx) * gy);
  double zsum = 0;
  for (int j = 0; j < gy; ++j)
    for (int i = 0; i < gx; ++i) {
      const int n = m.node_index(i % m.nx, j % m.ny, m.nz - 1);
      const std::size_t g = s.grid_index(i, j);
      s.position[3 * g + 0] = float(x[3 * n + 0] + (i == m.nx ? m.box_x : 0.0));
      s.position[3 * g + 1] = float(x[3 * n + 1] + (j == m.ny ? m.box_y : 0.0));
      s.position[3 * g + 2] = float(x[3 * n + 2]);
      if (i < m.nx && j < m.ny) zsum += x[3 * n + 2];
    }
  s.mean_height = float(zsum / (double(m.nx) * m.ny));
  for (const SurfaceTriangle& t : m.surface)
    for (int v = 0; v < 3; ++v) {
      const int local = t.node[v] - s0;
      const int i = local % m.nx + ((t.image >> (2 * v)) & 1) * m.nx;
      const int j = local / m.nx + ((t.image >> (2 * v + 1)) & 1) * m.ny;
      s.triangles.push_back(std::uint32_t(s.grid_index(i, j)));
    }

  // Stress and energy density: averages over the top-layer elements at each node.
  const std::size_t ns = std::size_t(m.nx) * m.ny;
  std::vector<Eigen::Matrix3d> sigma(ns, Eigen::Matrix3d::Zero());
  std::vector<double> energy(ns, 0.0);
  std::vector<int> count(ns, 0);
  const GrownShapes& shapes = sim.grown_shapes();
  const NeoHookean& mat = sim.material();
  for (const Tet& t : m.tets) {
    bool top = false;
    for (int v = 0; v < 4; ++v) top = top || t.node[v] >= s0;
    if (!top) continue;
    const Eigen::Matrix3d F = edge_matrix(m, t, x.data()) * shapes.dm_inv[t.shape];
    if (!(F.determinant() > 0.0)) continue;
    const Eigen::Matrix3d sg = mat.cauchy_stress(F);
    const double w = mat.energy_density(F);
    for (int v = 0; v < 4; ++v)
      if (t.node[v] >= s0) {
        sigma[t.node[v] - s0] += sg;
        energy[t.node[v] - s0] += w;
        ++count[t.node[v] - s0];
      }
  }
  const auto& contact = sim.contact_flags();
  std::vector<float> node_field[4];
  for (auto& f : node_field) f.resize(ns);
  for (std::size_t k = 0; k < ns; ++k) {
    const Eigen::Matrix3d avg = sigma[k] / std::max(1, count[k]);
    const double lowest =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(avg, Eigen::EigenvaluesOnly)
            .eigenvalues()[0];
    node_field[int(SurfaceField::kCompressiveStress)][k] = float(std::max(0.0, -lowest));
    node_field[int(SurfaceField::kHeight)][k] = float(x[3 * (s0 + k) + 2] - s.mean_height);
    node_field[int(SurfaceField::kEnergyDensity)][k] = float(energy[k] / std::max(1, count[k]));
    node_field[int(SurfaceField::kContact)][k] = float(contact[k]);
  }
  for (int f = 0; f < 4; ++f) {
    s.field[f].resize(std::size_t(gx) * gy);
    for (int j = 0; j < gy; ++j)
      for (int i = 0; i < gx; ++i)
        s.field[f][s.grid_index(i, j)] = node_field[f][(j % m.ny) * m.nx + i % m.nx];
  }
  add_side_faces(sim, s);
  s.step = d.step;
  s.lambda_x = d.lambda_x;
  s.lambda_y = d.lambda_y;
  s.energy_ratio = d.energy / d.energy_ref;
  s.sulci_I = d.sulci.I;
  s.sulci_Y = d.sulci.Y;
  s.flat_stress = float(homogeneous_compressive_stress(mat, d.lambda_x, d.lambda_y));
  s.flat_energy_density = float(homogeneous_energy_density(mat, d.lambda_x, d.lambda_y));
  return s;
}

}  // namespace sulci
