#include "app/bench_hessian_spectrum.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "sim/dynamics/newton_minimizer.h"
#include "sim/dynamics/simulation.h"
#include "sim/io/checkpoint.h"

namespace sulci_bench {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Ritz values of `steps` Lanczos steps on H from a fixed start vector.
Eigen::VectorXd ritz_values(const sulci::BlockSparseMatrix& H, int steps) {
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
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T).eigenvalues();
}

}  // namespace

int bench_hessian_spectrum(const std::string& path, int steps) {
  sulci::Checkpoint c;
  try {
    c = sulci::load_checkpoint(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci_bench: %s\n", e.what());
    return 2;
  }
  sulci::Simulation sim(c.scenario);
  sim.restore(c.state);
  const sulci::TetMesh& mesh = sim.mesh();
  std::vector<double> x = sim.state().x;
  std::printf("sulci_bench --hessian-spectrum: %s, %d x %d x %d nodes, %d Lanczos steps\n",
              path.c_str(), mesh.nx, mesh.ny, mesh.nz, steps);
  std::printf("%-16s %10s %12s %12s   %s\n", "energy", "residual", "highest", "negative",
              "lowest Ritz values (mu a)");
  for (const bool with_contact : {false, true}) {
    if (with_contact && !sim.contact()) continue;
    // Its own contact model: the lists follow these positions alone.
    sulci::ContactModel contact(mesh,
                                sim.contact() ? sim.contact()->params() : sulci::ContactParams{});
    const sulci::EnergyTerms terms{&mesh, &sim.grown_shapes(), sim.material(),
                                   with_contact ? &contact : nullptr,
                                   with_contact ? sim.mold() : nullptr};
    sulci::NewtonMinimizer newton(mesh);
    sulci::NewtonMinimizer::Evaluation at;
    newton.evaluate(terms, x.data(), at);
    newton.assemble(terms, x.data());
    const Eigen::VectorXd ritz = ritz_values(newton.hessian(), steps);
    int negative = 0;
    for (int k = 0; k < ritz.size(); ++k) negative += ritz(k) < 0.0;
    std::printf("%-16s %10.3g %12.4g %12d  ", with_contact ? "whole energy" : "elastic part",
                at.residual, ritz(ritz.size() - 1), negative);
    for (int k = 0; k < std::min<int>(6, int(ritz.size())); ++k) std::printf(" %.4g", ritz(k));
    std::printf("\n");
  }
  std::printf(
      "A negative Ritz value bounds the lowest eigenvalue from above: the state is no "
      "minimum.\n");
  return 0;
}

}  // namespace sulci_bench
