#include "sim/analysis/surface_analysis.h"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <utility>

#include "sim/dynamics/simulation.h"

namespace sulci {

namespace {

// |DFT|^2 of the height field less its mean, index l * nx + k (separable:
// rows, then columns).
std::vector<double> power_spectrum(const std::vector<double>& h, int nx, int ny) {
  double mean = 0.0;
  for (double v : h) mean += v;
  mean /= double(h.size());
  using C = std::complex<double>;
  std::vector<C> a(h.size());
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nx; ++k) {
      C s = 0;
      for (int i = 0; i < nx; ++i)
        s += (h[std::size_t(j) * nx + i] - mean) * std::polar(1.0, -2 * M_PI * k * i / nx);
      a[std::size_t(j) * nx + k] = s;
    }
  std::vector<double> power(h.size());
  for (int k = 0; k < nx; ++k)
    for (int l = 0; l < ny; ++l) {
      C s = 0;
      for (int j = 0; j < ny; ++j)
        s += a[std::size_t(j) * nx + k] * std::polar(1.0, -2 * M_PI * l * j / ny);
      power[std::size_t(l) * nx + k] = std::norm(s);
    }
  return power;
}

// The wavevector of spectrum entry (k, l).
std::pair<double, double> wavevector(int k, int l, int nx, int ny, double box_x, double box_y) {
  const int kk = k <= nx / 2 ? k : k - nx, ll = l <= ny / 2 ? l : l - ny;
  return {2 * M_PI * kk / box_x, 2 * M_PI * ll / box_y};
}

// The top surface's heights, index j * nx + i.
std::vector<double> surface_heights(const Simulation& sim) {
  const TetMesh& m = sim.mesh();
  const int s0 = m.first_surface_node();
  std::vector<double> h(std::size_t(m.nx) * m.ny);
  for (std::size_t k = 0; k < h.size(); ++k) h[k] = sim.state().x[3 * (s0 + k) + 2];
  return h;
}

}  // namespace

double dominant_wavelength(const std::vector<double>& h, int nx, int ny, double box_x,
                           double box_y) {
  const std::vector<double> power = power_spectrum(h, nx, ny);
  // Radial average in bins of 2 pi / box_x.
  const double dq = 2 * M_PI / box_x;
  const int bins = int(std::hypot(nx / 2 + 1, ny / 2 + 1)) + 2;
  std::vector<double> sum(std::size_t(bins), 0.0), qsum(std::size_t(bins), 0.0);
  std::vector<int> count(std::size_t(bins), 0);
  for (int l = 0; l < ny; ++l)
    for (int k = 0; k < nx; ++k) {
      const auto [qx, qy] = wavevector(k, l, nx, ny, box_x, box_y);
      const double q = std::hypot(qx, qy);
      const int b = int(std::lround(q / dq));
      if (b <= 0 || b >= bins) continue;
      sum[std::size_t(b)] += power[std::size_t(l) * nx + k];
      qsum[std::size_t(b)] += q * power[std::size_t(l) * nx + k];
      ++count[std::size_t(b)];
    }
  int peak = 0;
  double best = 0.0;
  for (int b = 1; b < bins; ++b)
    if (count[std::size_t(b)] && sum[std::size_t(b)] / count[std::size_t(b)] > best) {
      best = sum[std::size_t(b)] / count[std::size_t(b)];
      peak = b;
    }
  if (peak == 0 || !(best > 1e-24)) return 0.0;
  double p = 0.0, pq = 0.0;
  for (int b = std::max(1, peak - 1); b <= std::min(bins - 1, peak + 1); ++b) {
    p += sum[std::size_t(b)];
    pq += qsum[std::size_t(b)];
  }
  return 2 * M_PI / (pq / p);
}

double dominant_spacing(const Simulation& sim) {
  const TetMesh& m = sim.mesh();
  return dominant_wavelength(surface_heights(sim), m.nx, m.ny, m.box_x, m.box_y) /
         ((m.nz - 1) * m.a);
}

double wavevector_anisotropy(const std::vector<double>& h, int nx, int ny, double box_x,
                             double box_y) {
  const std::vector<double> power = power_spectrum(h, nx, ny);
  double along = 0.0, total = 0.0;
  for (int l = 0; l < ny; ++l)
    for (int k = 0; k < nx; ++k) {
      const auto [qx, qy] = wavevector(k, l, nx, ny, box_x, box_y);
      const double p = power[std::size_t(l) * nx + k], q2 = qx * qx + qy * qy;
      if (!(q2 > 0.0)) continue;
      along += p * (qx * qx - qy * qy) / q2;
      total += p;
    }
  return total > 1e-24 ? along / total : 0.0;
}

double surface_anisotropy(const Simulation& sim) {
  const TetMesh& m = sim.mesh();
  return wavevector_anisotropy(surface_heights(sim), m.nx, m.ny, m.box_x, m.box_y);
}

std::vector<ProfilePoint> surface_profile(const Simulation& sim, double y_ref) {
  const TetMesh& m = sim.mesh();
  int j = int(std::lround(y_ref / m.dy)) % m.ny;
  if (j < 0) j += m.ny;
  std::vector<ProfilePoint> out;
  for (int i = 0; i < m.nx; ++i) {
    const int n = m.node_index(i, j, m.nz - 1);
    out.push_back({sim.state().x[3 * std::size_t(n)], sim.state().x[3 * std::size_t(n) + 2]});
  }
  return out;
}

namespace {

// Calls visit(tet, energy density, reference volume) for every element.
template <class Visit>
void for_each_density(const Simulation& sim, Visit&& visit) {
  const TetMesh& m = sim.mesh();
  const GrownShapes& shapes = sim.grown_shapes();
  for (const Tet& t : m.tets) {
    const Eigen::Matrix3d F = edge_matrix(m, t, sim.state().x.data()) * shapes.dm_inv[t.shape];
    const double w = F.determinant() > 0.0 ? sim.material().energy_density(F) : 0.0;
    visit(t, w, shapes.volume[t.shape]);
  }
}

}  // namespace

std::vector<double> column_energy_map(const Simulation& sim) {
  const TetMesh& m = sim.mesh();
  const std::size_t cells = std::size_t(m.nx) * m.ny;
  std::vector<double> energy(cells, 0.0), volume(cells, 0.0);
  // An element belongs to the column of its lowest-index vertex's (i, j) cell
  // corner nearest its centroid: the column of its reference centroid.
  for_each_density(sim, [&](const Tet& t, double w, double v) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      c += Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * std::size_t(t.node[k])]) +
           image_offset(m, t.image, k);
    c /= 4.0;
    const int i = int(std::floor(c.x() / m.dx)) % m.nx, j = int(std::floor(c.y() / m.dy)) % m.ny;
    const std::size_t cell = std::size_t(j) * m.nx + std::size_t(i);
    energy[cell] += w * v;
    volume[cell] += v;
  });
  for (std::size_t c = 0; c < cells; ++c) energy[c] = volume[c] > 0 ? energy[c] / volume[c] : 0.0;
  return energy;
}

std::vector<double> layer_energy_profile(const Simulation& sim) {
  const TetMesh& m = sim.mesh();
  std::vector<double> energy(std::size_t(m.nz - 1), 0.0), volume(std::size_t(m.nz - 1), 0.0);
  const int per_layer = m.nx * m.ny;
  for_each_density(sim, [&](const Tet& t, double w, double v) {
    int lowest = t.node[0];
    for (int k = 1; k < 4; ++k) lowest = std::min(lowest, int(t.node[k]));
    const std::size_t layer = std::size_t(lowest / per_layer);
    energy[layer] += w * v;
    volume[layer] += v;
  });
  for (std::size_t k = 0; k < energy.size(); ++k) energy[k] /= volume[k];
  return energy;
}

}  // namespace sulci
