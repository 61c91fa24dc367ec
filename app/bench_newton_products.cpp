#include "app/bench_newton_products.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/bench_timing.h"
#include "sim/dynamics/lattice_multigrid.h"
#include "sim/dynamics/newton_minimizer.h"
#include "sim/dynamics/simulation.h"
#include "sim/elastic/cube_kernel.h"
#include "sim/elastic/elastic_hessian_product.h"

namespace sulci_bench {

int bench_newton_products(int nx, int ny, int nz, int repeats) {
  sulci::Scenario s;
  s.mesh.nx = nx;
  s.mesh.ny = ny;
  s.mesh.nz = nz;
  s.perturbation.amplitude = 0.05;
  s.dynamics.integrator = sulci::Integrator::kNewton;
  sulci::Simulation sim(s);
  // The fast force pass of the same layer, the unit a user knows.
  sulci::CubeKernel kernel(sim.mesh());
  kernel.set_shapes(sim.grown_shapes(), sim.material());
  const sulci::TetMesh& mesh = sim.mesh();
  const std::vector<double> x = sim.state().x;
  const double tets = double(mesh.tets.size());
  // Elastic terms only: the products' own cost, without the few contact pairs.
  const sulci::EnergyTerms terms{&mesh, &sim.grown_shapes(), sim.material(), nullptr, nullptr};
  const sulci::ElasticHessianProduct product(mesh);
  sulci::NewtonMinimizer newton(mesh);
  sulci::NewtonMinimizer::Evaluation e;
  newton.evaluate(terms, x.data(), e);
  newton.assemble(terms, x.data());
  const std::size_t free0 = 3 * std::size_t(mesh.first_free_node());
  const std::size_t n = x.size() - free0;
  std::vector<double> v(x.size(), 0.0), out(x.size()), y(n), z(n);
  for (std::size_t i = free0; i < x.size(); ++i) v[i] = 1e-3 * double((i * 7919) % 1000);
  const double blocks = double(newton.hessian().column().size());
  // A V-cycle on the PSD (projected) matrix, as the solver's preconditioner
  // runs one on its PSD surrogate: the same pattern, so the same cost.
  newton.assemble_projected(terms, x.data());
  sulci::LatticeMultigrid multigrid(nx, ny, nz);
  multigrid.setup(newton.projected_hessian());
  std::printf(
      "sulci_bench --newton-products: %d x %d x %d nodes, %.0f tetrahedra, lambda 0.54 roughened "
      "0.05 a, elastic terms only, median of %d repeats\n",
      nx, ny, nz, tets, repeats);
  std::printf("%-44s %8s %12s %14s\n", "benchmark", "threads", "ns/tet", "fast passes");
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const double fast_pass =
        median_seconds(repeats, [&] { kernel.set_forces(x.data(), out.data()); });
    auto row = [&](const char* name, double seconds) {
      std::printf("%-44s %8d %12.2f %14.2f\n", name, threads, seconds / tets * 1e9,
                  seconds / fast_pass);
    };
    row("force pass, fast (float)", fast_pass);
    row("force pass + energy, double (Newton's)",
        median_seconds(repeats, [&] { newton.evaluate(terms, x.data(), e); }));
    row("assemble exact + surrogate + multigrid",
        median_seconds(repeats, [&] { newton.assemble(terms, x.data()); }));
    // The projected blocks alone: made once per assemble().
    std::vector<double> projected_times;
    for (int r = 0; r < repeats; ++r) {
      newton.assemble(terms, x.data());
      const auto t0 = std::chrono::steady_clock::now();
      newton.assemble_projected(terms, x.data());
      projected_times.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(projected_times.begin(), projected_times.end());
    row("assemble projected (closed-form modes)", projected_times[projected_times.size() / 2]);
    row("H v, assembled exact matrix",
        median_seconds(repeats, [&] { newton.hessian().multiply(v.data() + free0, y.data()); }));
    row("H v, matrix-free (elastic)", median_seconds(repeats, [&] {
          std::fill(out.begin(), out.end(), 0.0);
          product.add(sim.grown_shapes(), sim.material(), x.data(), v.data(), out.data());
        }));
    row("multigrid V-cycle (on the projected matrix)",
        median_seconds(repeats, [&] { multigrid.apply(y.data(), z.data()); }));
  }
  std::printf(
      "assembled exact matrix: %.0f blocks of 3 x 3, %.1f bytes per tetrahedron (the surrogate "
      "as much again); matrix-free product: none\n",
      blocks, blocks * 72.0 / tets);
  return 0;
}

}  // namespace sulci_bench
