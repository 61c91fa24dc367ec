#include "sim/analysis/flat_stability.h"

#include <omp.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <utility>

#include "sim/dynamics/newton_minimizer.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

namespace {

constexpr int kSmall = 4;  // columns of the box the couplings come from
constexpr int kCell = 2;   // columns after which the 5-tetrahedron split repeats

// One 3 x 3 block of the Hessian: from a node of the 2 x 2 cell to a node
// `dx`, `dy` columns away (whose place in the cell is `to`).
struct Coupling {
  int from, to, dx, dy;
  Eigen::Matrix3d block;
};

// Index of a free node within the 2 x 2 block of columns.
int cell_index(int i, int j, int k) {
  return ((k - 1) * kCell + j) * kCell + i;
}

// The exact Hessian of the flat layer at the stretch, read off the 4 x 4 box.
std::vector<Coupling> couplings(const Scenario& small, double lambda_x, double lambda_y) {
  Scenario s = small;
  s.load.lambda_x = lambda_x;
  s.load.lambda_y = lambda_y;
  Simulation sim(s);
  const TetMesh& mesh = sim.mesh();
  const BlockSparseMatrix h = elastic_hessian(sim);
  const int first = mesh.first_free_node(), plane = kSmall * kSmall;
  std::vector<Coupling> out;
  for (int k = 1; k < mesh.nz; ++k)
    for (int j = 0; j < kCell; ++j)
      for (int i = 0; i < kCell; ++i) {
        const int row = k * plane + j * kSmall + i - first;
        for (std::int64_t b = h.row_start()[std::size_t(row)];
             b < h.row_start()[std::size_t(row) + 1]; ++b) {
          const int n = h.column()[std::size_t(b)] + first;
          const int i2 = n % kSmall, j2 = (n / kSmall) % kSmall, k2 = n / plane;
          // Neighbours lie within one column; two away would be ambiguous.
          const auto wrap = [](int d) { return d > kSmall / 2 ? d - kSmall : d; };
          const int dx = wrap((i2 - i + kSmall) % kSmall), dy = wrap((j2 - j + kSmall) % kSmall);
          if (std::abs(dx) > 1 || std::abs(dy) > 1)
            throw std::logic_error("flat_stability: a coupling reaches past one column");
          Coupling c;
          c.from = cell_index(i, j, k);
          c.to = cell_index((i + dx + kCell) % kCell, (j + dy + kCell) % kCell, k2);
          c.dx = dx;
          c.dy = dy;
          c.block = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(h.value(b));
          out.push_back(c);
        }
      }
  return out;
}

// The Bloch matrix of wave (mx, my) of a box of nx x ny columns.
Eigen::MatrixXcd bloch_matrix(const std::vector<Coupling>& cs, int nz, int nx, int ny, int mx,
                              int my) {
  const int n = 3 * kCell * kCell * (nz - 1);
  Eigen::MatrixXcd m = Eigen::MatrixXcd::Zero(n, n);
  const double qx = 2.0 * std::numbers::pi * mx / nx, qy = 2.0 * std::numbers::pi * my / ny;
  for (const Coupling& c : cs) {
    const std::complex<double> phase = std::polar(1.0, qx * c.dx + qy * c.dy);
    m.block(3 * c.from, 3 * c.to, 3, 3) += phase * c.block.cast<std::complex<double>>();
  }
  return m;
}

// The waves to solve: of (m, -m) only one, as the Hessian is real, the
// matrix of -q is the conjugate of q's, with the same eigenvalues.
std::vector<std::pair<int, int>> distinct_waves(int nx, int ny) {
  const int wx = nx / kCell, wy = ny / kCell;
  std::vector<std::pair<int, int>> out;
  for (int my = 0; my < wy; ++my)
    for (int mx = 0; mx < wx; ++mx) {
      const int cx = (wx - mx) % wx, cy = (wy - my) % wy;
      if (std::make_pair(cy, cx) >= std::make_pair(my, mx)) out.emplace_back(mx, my);
    }
  return out;
}

}  // namespace

BlockSparseMatrix elastic_hessian(const Simulation& sim) {
  std::vector<double> x = sim.state().x;
  const EnergyTerms terms{&sim.mesh(), &sim.grown_shapes(), sim.material(), nullptr, nullptr};
  NewtonMinimizer newton(sim.mesh());
  NewtonMinimizer::Evaluation e;
  newton.evaluate(terms, x.data(), e);
  newton.assemble(terms, x.data());
  return newton.hessian();
}

FlatLayerStability::FlatLayerStability(const Scenario& scenario)
    : small_(scenario), nx_(int(scenario.mesh.nx)), ny_(int(scenario.mesh.ny)) {
  validate(scenario);
  if (scenario.mesh.kind != MeshKind::kRect)
    throw ScenarioError(
        "the flat layer's stability is computed for the rectangular mesh only (mesh.kind "
        "\"rect\")");
  // The same lattice spacings in a box of 4 x 4 columns.
  MeshSpec& m = small_.mesh;
  if (m.side_x > 0) m.side_x *= double(kSmall) / double(m.nx);
  if (m.side_y > 0) m.side_y *= double(kSmall) / double(m.ny);
  m.nx = m.ny = kSmall;
  // Each thread holds a dense complex matrix of 12 (nz - 1) rows and its
  // solver's workspace (about three such matrices).
  const double rows = 12.0 * double(m.nz - 1);
  const double bytes = 3.0 * 16.0 * rows * rows * std::max(1, omp_get_max_threads());
  if (bytes > 0.8 * available_memory_bytes())
    throw ScenarioError("the stability analysis of " + std::to_string(m.nz) +
                        " node layers needs about " + std::to_string(int(bytes / 1e9 + 0.5)) +
                        " GB for its dense matrices (" +
                        std::to_string(int(available_memory_bytes() / 1e9)) +
                        " GB available): allowed fewer layers or threads");
  small_.perturbation.amplitude = 0.0;
  small_.protocol = ProtocolSpec{};
  small_.mold = MoldSpec{};
}

StabilityMode FlatLayerStability::lowest(double lambda_x, double lambda_y) const {
  const std::vector<Coupling> cs = couplings(small_, lambda_x, lambda_y);
  const int nz = int(small_.mesh.nz);
  const std::vector<std::pair<int, int>> waves = waves_.empty() ? distinct_waves(nx_, ny_) : waves_;
  std::vector<double> lowest(waves.size());
  // Waves are independent: each thread takes whole ones; the minimum is
  // then found in wave order, the same on any thread count.
#pragma omp parallel for schedule(dynamic)
  for (std::size_t w = 0; w < waves.size(); ++w) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(
        bloch_matrix(cs, nz, nx_, ny_, waves[w].first, waves[w].second), Eigen::EigenvaluesOnly);
    lowest[w] = eig.eigenvalues()(0);
  }
  const std::size_t w =
      std::size_t(std::min_element(lowest.begin(), lowest.end()) - lowest.begin());
  return {lowest[w], waves[w].first, waves[w].second};
}

bool FlatLayerStability::stable(double lambda_x, double lambda_y) const {
  const std::vector<Coupling> cs = couplings(small_, lambda_x, lambda_y);
  const int nz = int(small_.mesh.nz);
  const std::vector<std::pair<int, int>> waves = waves_.empty() ? distinct_waves(nx_, ny_) : waves_;
  int failed = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : failed)
  for (std::size_t w = 0; w < waves.size(); ++w) {
    const Eigen::LLT<Eigen::MatrixXcd> llt(
        bloch_matrix(cs, nz, nx_, ny_, waves[w].first, waves[w].second));
    failed += llt.info() != Eigen::Success;
  }
  return failed == 0;
}

void FlatLayerStability::set_waves(std::vector<std::pair<int, int>> waves) {
  for (const auto& [mx, my] : waves)
    if (mx < 0 || my < 0 || mx >= nx_ / kCell || my >= ny_ / kCell)
      throw ScenarioError("wave (" + std::to_string(mx) + ", " + std::to_string(my) +
                          ") is not one of the box's: allowed 0 to " +
                          std::to_string(nx_ / kCell - 1) + " along x and 0 to " +
                          std::to_string(ny_ / kCell - 1) + " along y");
  waves_ = std::move(waves);
}

StabilityThreshold FlatLayerStability::threshold(double ratio, double tolerance,
                                                 double lowest_lambda) const {
  const auto lambda_y = [ratio](double lx) { return 1.0 + ratio * (lx - 1.0); };
  StabilityThreshold t;
  t.stable = 1.0;
  t.unstable = lowest_lambda;
  if (stable(t.unstable, lambda_y(t.unstable)))
    throw ScenarioError("the flat layer is still stable at lambda_x = " +
                        std::to_string(lowest_lambda) + ": no threshold above it");
  while (t.stable - t.unstable > tolerance) {
    const double mid = 0.5 * (t.stable + t.unstable);
    if (mid == t.stable || mid == t.unstable) break;  // the doubles' own resolution
    (stable(mid, lambda_y(mid)) ? t.stable : t.unstable) = mid;
  }
  t.mode = lowest(t.unstable, lambda_y(t.unstable));
  return t;
}

std::vector<double> FlatLayerStability::spectrum(double lambda_x, double lambda_y) const {
  const std::vector<Coupling> cs = couplings(small_, lambda_x, lambda_y);
  const int nz = int(small_.mesh.nz);
  std::vector<double> out;
  for (int my = 0; my < ny_ / kCell; ++my)
    for (int mx = 0; mx < nx_ / kCell; ++mx) {
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(
          bloch_matrix(cs, nz, nx_, ny_, mx, my), Eigen::EigenvaluesOnly);
      for (int k = 0; k < eig.eigenvalues().size(); ++k) out.push_back(eig.eigenvalues()(k));
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sulci
