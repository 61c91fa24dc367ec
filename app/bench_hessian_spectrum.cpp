#include "app/bench_hessian_spectrum.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/bench_state.h"
#include "sim/contact/contact_hessian.h"
#include "sim/contact/contact_pair_batch.h"
#include "sim/dynamics/block_sparse_matrix.h"
#include "sim/dynamics/newton_minimizer.h"
#include "sim/dynamics/simulation.h"
#include "sim/io/checkpoint.h"

namespace sulci_bench {

namespace {

// The project's ordered (thread-count independent) sum.
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return sulci::ordered_dot(a.data(), b.data(), std::int64_t(a.size()));
}

// Ritz values of `steps` Lanczos steps on H from a fixed start vector, and
// the Ritz vector of the lowest.
struct Ritz {
  Eigen::VectorXd values;
  std::vector<double> lowest;
};
Ritz lanczos(const sulci::BlockSparseMatrix& H, int steps) {
  const std::size_t n = 3 * std::size_t(H.rows());
  std::vector<std::vector<double>> basis;
  std::vector<double> v(n), w(n), alpha, beta;
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(0.37 * double(i) + 1.0);
  const double norm = std::sqrt(dot(v, v));
  for (double& a : v) a /= norm;
  for (int j = 0; j < steps; ++j) {
    basis.push_back(v);
    H.multiply(v.data(), w.data());
    alpha.push_back(dot(v, w));
    // Twice against the whole basis: the Ritz values stay free of ghosts.
    for (int pass = 0; pass < 2; ++pass)
      for (const std::vector<double>& q : basis) {
        const double c = dot(q, w);
        for (std::size_t i = 0; i < n; ++i) w[i] -= c * q[i];
      }
    const double b = std::sqrt(dot(w, w));
    if (!(b > 0.0)) break;
    beta.push_back(b);
    for (std::size_t i = 0; i < n; ++i) v[i] = w[i] / b;
  }
  const int m = int(alpha.size());
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m, m);
  for (int j = 0; j < m; ++j) {
    T(j, j) = alpha[std::size_t(j)];
    if (j + 1 < m) T(j, j + 1) = T(j + 1, j) = beta[std::size_t(j)];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T);
  Ritz out;
  out.values = es.eigenvalues();
  out.lowest.assign(n, 0.0);
  for (int j = 0; j < m; ++j)
    for (std::size_t i = 0; i < n; ++i)
      out.lowest[i] += es.eigenvectors()(j, 0) * basis[std::size_t(j)][i];
  return out;
}

// u^T H u of the contact pairs in range, by kind: vertex-triangle, edge-edge
// in the parallel weight's soft zone, other edge-edge; and the most negative pair.
void split_by_pairs(const sulci::ContactModel& contact, const double* x, std::size_t free0,
                    const std::vector<double>& u) {
  std::vector<sulci::ContactModel::PairInRange> pairs;
  contact.pairs_in_range(x, pairs);
  double sum[3] = {0.0, 0.0, 0.0}, worst = 0.0;
  int count[3] = {0, 0, 0}, worst_kind = -1;
  for (const sulci::ContactModel::PairInRange& p : pairs) {
    const sulci::PairHessian h =
        sulci::pair_hessian(p.vertex_triangle, p.corner, contact.params(), false);
    Eigen::Matrix<double, 12, 1> q;
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) {
        const std::int64_t i = 3 * std::int64_t(p.node[a]) + d - std::int64_t(free0);
        q(3 * a + d) = i >= 0 ? u[std::size_t(i)] : 0.0;
      }
    int kind = 0;
    if (!p.vertex_triangle) {
      const Eigen::Vector3d e1 = p.corner[1] - p.corner[0], e2 = p.corner[3] - p.corner[2];
      const double sin2 = e1.cross(e2).squaredNorm() / (e1.squaredNorm() * e2.squaredNorm());
      kind = sin2 < sulci::kParallelSin2 ? 1 : 2;
    }
    const double r = q.dot(h.hessian * q);
    sum[kind] += r;
    ++count[kind];
    if (r < worst) {
      worst = r;
      worst_kind = kind;
    }
  }
  const char* names[3] = {"vertex-triangle", "edge-edge near parallel", "edge-edge"};
  std::printf("  pairs: %s %.4g (%d), %s %.4g (%d), %s %.4g (%d)\n", names[0], sum[0], count[0],
              names[1], sum[1], count[1], names[2], sum[2], count[2]);
  if (worst_kind >= 0) std::printf("  most negative pair: %s, %.4g\n", names[worst_kind], worst);
}

}  // namespace

int bench_hessian_spectrum(const std::string& path, int steps) {
  sulci::Checkpoint c;
  if (!sulci_bench::read_state(path, c)) return 2;
  sulci::Simulation sim(c.scenario);
  sim.restore(c.state);
  const sulci::TetMesh& mesh = sim.mesh();
  std::vector<double> x = sim.state().x;
  // The Lanczos basis holds every step's vector: bounded before any is made.
  const double basis_bytes = double(steps) * 8.0 * double(x.size());
  constexpr double kMaxBasisBytes = 4.0 * 1024 * 1024 * 1024;
  if (basis_bytes > kMaxBasisBytes) {
    std::fprintf(stderr,
                 "sulci_bench: %d Lanczos steps on %zu nodes need %.1f GB for the basis; allowed: "
                 "at most %d steps on this state (4 GB)\n",
                 steps, x.size() / 3, basis_bytes / 1e9,
                 int(kMaxBasisBytes / (8.0 * double(x.size()))));
    return 2;
  }
  std::printf("sulci_bench --hessian-spectrum: %s, %d x %d x %d nodes, %d Lanczos steps\n",
              path.c_str(), mesh.nx, mesh.ny, mesh.nz, steps);
  std::printf("%-16s %10s %12s %12s   %s\n", "energy", "residual", "highest", "negative",
              "lowest Ritz values (mu a)");
  const std::size_t free0 = 3 * std::size_t(mesh.first_free_node());
  sulci::ContactModel contact(mesh,
                              sim.contact() ? sim.contact()->params() : sulci::ContactParams{});
  const sulci::EnergyTerms elastic{&mesh, &sim.grown_shapes(), sim.material(), nullptr, nullptr};
  const sulci::EnergyTerms whole{&mesh, &sim.grown_shapes(), sim.material(),
                                 sim.contact() ? &contact : nullptr, sim.mold()};
  sulci::NewtonMinimizer elastic_part(mesh), all(mesh);
  sulci::NewtonMinimizer::Evaluation at;
  Ritz lowest_whole;
  for (const bool with_contact : {false, true}) {
    sulci::NewtonMinimizer& newton = with_contact ? all : elastic_part;
    const sulci::EnergyTerms& terms = with_contact ? whole : elastic;
    newton.evaluate(terms, x.data(), at);
    newton.assemble(terms, x.data());
    Ritz ritz = lanczos(newton.hessian(), steps);
    int negative = 0;
    for (int k = 0; k < ritz.values.size(); ++k) negative += ritz.values(k) < 0.0;
    std::printf("%-16s %10.3g %12.4g %12d  ", with_contact ? "whole energy" : "elastic part",
                at.residual, ritz.values(ritz.values.size() - 1), negative);
    for (int k = 0; k < std::min<int>(6, int(ritz.values.size())); ++k)
      std::printf(" %.4g", ritz.values(k));
    std::printf("\n");
    if (with_contact) lowest_whole = std::move(ritz);
  }
  // The lowest mode's Rayleigh quotient, term by term.
  const std::vector<double>& u = lowest_whole.lowest;
  std::vector<double> hu(u.size());
  all.hessian().multiply(u.data(), hu.data());
  const double total = dot(u, hu) / dot(u, u);
  elastic_part.hessian().multiply(u.data(), hu.data());
  std::printf("the lowest mode of the whole energy, u^T H u / u^T u = %.4g: elastic part %.4g\n",
              total, dot(u, hu) / dot(u, u));
  if (sim.contact()) split_by_pairs(contact, x.data(), free0, u);
  std::printf(
      "A negative Ritz value bounds the lowest eigenvalue from above: the state is no "
      "minimum.\n");
  return 0;
}

}  // namespace sulci_bench
