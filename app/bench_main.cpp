// sulci_bench: nanoseconds per tetrahedron per step of the force pass and of
// a whole step, with 1 and 2 threads, median of repeats. A benchmark, not a test.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/dynamics/simulation.h"
#include "sim/elastic/cube_kernel.h"
#include "sim/io/checkpoint.h"

namespace {

template <class F>
double median_seconds(int repeats, F&& body) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    body();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Contact cost on a saved (sulcified) state: the broad phase, the pair
// evaluation and a whole step, beside the elastic pass.
int bench_contact(const std::string& path, int repeats, int steps) {
  sulci::Checkpoint c;
  try {
    c = sulci::load_checkpoint(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci_bench: %s\n", e.what());
    return 2;
  }
  // The fast force pass wherever it applies, whatever the run that saved
  // the state used.
  c.scenario.dynamics.kernel = sulci::ForceKernel::kAuto;
  sulci::Simulation sim(c.scenario);
  sim.restore(c.state);
  const sulci::Diagnostics d = sulci::measure_state(sim);
  const double tets = double(sim.mesh().tets.size());
  sulci::ContactModel model(sim.mesh(),
                            sim.contact() ? sim.contact()->params() : sulci::ContactParams{});
  std::vector<double> f(sim.state().x.size());
  std::printf(
      "sulci_bench: state %s, %d x %d x %d nodes, %.0f tetrahedra, %lld contacts, median of %d "
      "repeats\n",
      path.c_str(), sim.mesh().nx, sim.mesh().ny, sim.mesh().nz, tets,
      static_cast<long long>(d.contacts), repeats);
  std::printf("%-34s %8s %14s %14s\n", "benchmark", "threads", "ms/call", "ns/tet");
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const double rebuild = median_seconds(repeats, [&] {
      model.invalidate();
      model.add_forces(sim.state().x.data(), f.data(), nullptr);
    });
    const double pairs =
        median_seconds(repeats, [&] { model.add_forces(sim.state().x.data(), f.data(), nullptr); });
    const double elastic = median_seconds(repeats, [&] { sim.evaluate_forces(); });
    auto row = [&](const char* name, double seconds) {
      std::printf("%-34s %8d %14.3f %14.2f\n", name, threads, seconds * 1e3, seconds / tets * 1e9);
    };
    row("contact: rebuild + pairs", rebuild);
    row("contact: near pairs only", pairs);
    row("force pass (elastic + contact)", elastic);
    // Whole steps from the state under each integrator, with how often the
    // contact lists were made again.
    for (const sulci::Integrator integrator :
         {sulci::Integrator::kDamped, sulci::Integrator::kFire}) {
      sulci::Scenario run = c.scenario;
      run.dynamics.integrator = integrator;
      sulci::Simulation stepper(run);
      stepper.restore(c.state);
      const sulci::ContactModel* cm = stepper.contact();
      const double step = median_seconds(repeats, [&] { stepper.advance(steps); }) / steps;
      const std::string name = "whole step (" + sulci::mode_name(integrator) + ")";
      row(name.c_str(), step);
      std::printf(
          "%-34s %8d %14lld   grid rebuilds, %lld partial updates, %lld near-list updates in %d "
          "steps\n",
          "", threads, static_cast<long long>(cm ? cm->rebuilds() : 0),
          static_cast<long long>(cm ? cm->partial_updates() : 0),
          static_cast<long long>(cm ? cm->near_refreshes() : 0), repeats * steps);
    }
  }
  std::printf("candidate pairs: %zu, near pairs: %zu\n", model.candidate_pairs(),
              model.near_pairs());
  return 0;
}

// Steps and seconds each minimiser needs to bring the same out-of-equilibrium
// layer (thickened by 10 %, surface roughened by 0.2 a, at lambda = 0.8 where
// the flat state is the minimum) within 0.1 % of the relaxed energy U_ref.
int bench_relax(int nx, int ny, int nz) {
  std::printf(
      "sulci_bench --relax: %d x %d x %d nodes, lambda 0.8, 2 threads; energy checked every 10 "
      "steps\n",
      nx, ny, nz);
  std::printf("%-10s %10s %10s %14s\n", "minimiser", "steps", "seconds", "U/U_ref - 1");
  omp_set_num_threads(2);
  for (const sulci::Integrator integrator :
       {sulci::Integrator::kDamped, sulci::Integrator::kFire}) {
    sulci::Scenario s;
    s.mesh.nx = nx;
    s.mesh.ny = ny;
    s.mesh.nz = nz;
    s.load.lambda_x = s.load.lambda_y = 0.8;
    s.perturbation.amplitude = 0.2;
    s.dynamics.integrator = integrator;
    sulci::Simulation sim(s);
    sulci::DynamicState st = sim.state();
    for (std::size_t n = 0; n < st.x.size(); n += 3) st.x[n + 2] *= 1.1;
    sim.restore(st);
    const auto start = std::chrono::steady_clock::now();
    double excess = 1.0;
    while (sim.step_count() < 400000) {
      sim.advance(10);
      const sulci::Diagnostics d = sulci::measure_state(sim);
      excess = d.energy / d.energy_ref - 1.0;
      if (excess < 1e-3) break;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-10s %10lld %10.1f %14.2e\n", sulci::mode_name(integrator).c_str(),
                static_cast<long long>(sim.step_count()), seconds, excess);
  }
  return 0;
}

// The pattern each integrator reaches from the same perturbed layer: the
// default scenario (96 x 96 x 13 at lambda 0.54, fast kernel) for `steps`.
int bench_patterns(std::int64_t steps) {
  std::printf("sulci_bench --patterns: default scenario, fast kernel, %lld steps each, 2 threads\n",
              static_cast<long long>(steps));
  std::printf("%-10s %10s %12s %10s %6s %6s %9s\n", "minimiser", "seconds", "U/U_ref", "contacts",
              "I", "Y", "networks");
  omp_set_num_threads(2);
  for (const sulci::Integrator integrator :
       {sulci::Integrator::kDamped, sulci::Integrator::kFire}) {
    sulci::Scenario s;
    s.dynamics.integrator = integrator;
    s.dynamics.kernel = sulci::ForceKernel::kFast;
    sulci::Simulation sim(s);
    const auto start = std::chrono::steady_clock::now();
    while (sim.step_count() < steps) sim.advance(steps - sim.step_count());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const sulci::Diagnostics d = sulci::measure_state(sim);
    std::printf("%-10s %10.1f %12.6f %10lld %6d %6d %9d\n", sulci::mode_name(integrator).c_str(),
                seconds, d.energy / d.energy_ref, static_cast<long long>(d.contacts), d.sulci.I,
                d.sulci.Y, d.sulci.networks);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--patterns") {
    const std::int64_t steps = argc >= 3 ? std::atoll(argv[2]) : 6000;
    if (steps < 1) {
      std::fprintf(stderr, "usage: sulci_bench --patterns [STEPS]\n");
      return 2;
    }
    return bench_patterns(steps);
  }
  if (argc >= 2 && std::string(argv[1]) == "--relax") {
    int dims[3] = {96, 96, 13};
    for (int i = 2; i < argc && i < 5; ++i) dims[i - 2] = std::atoi(argv[i]);
    if (dims[0] < 4 || dims[1] < 4 || dims[2] < 2) {
      std::fprintf(stderr, "usage: sulci_bench --relax [NX NY NZ]\n");
      return 2;
    }
    return bench_relax(dims[0], dims[1], dims[2]);
  }
  int nx = 100, ny = 100, nz = 21, repeats = 7, steps = 5;
  std::string state;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (k == "--nx")
      nx = v;
    else if (k == "--ny")
      ny = v;
    else if (k == "--nz")
      nz = v;
    else if (k == "--repeats")
      repeats = v;
    else if (k == "--state")
      state = argv[i + 1];
    else {
      std::fprintf(
          stderr,
          "usage: sulci_bench [--nx N] [--ny N] [--nz N] [--repeats R] [--state STATE.ckpt]\n");
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(
        stderr,
        "usage: sulci_bench [--nx N] [--ny N] [--nz N] [--repeats R] [--state STATE.ckpt]\n");
    return 2;
  }
  if (!state.empty()) return bench_contact(state, repeats, 20);
  // The reference pass and the fast cube kernel, side by side in one run.
  sulci::Scenario s;
  s.mesh.nx = nx;
  s.mesh.ny = ny;
  s.mesh.nz = nz;
  s.dynamics.kernel = sulci::ForceKernel::kReference;  // the default is the fast pass
  sulci::Simulation sim(s);
  sulci::Scenario sf = s;
  sf.dynamics.kernel = sulci::ForceKernel::kFast;
  sulci::Simulation fast(sf);
  sulci::CubeKernel kernel(fast.mesh());
  kernel.set_shapes(fast.grown_shapes(), fast.material());
  // The same with the supplement's internal viscosity (eta = 0.5 mu t).
  sulci::Scenario sv = s, svf = sf;
  sv.material.eta = svf.material.eta = 0.5;
  sulci::Simulation viscous(sv), viscous_fast(svf);
  std::vector<double> f(fast.state().x.size());
  const double tets = double(sim.mesh().tets.size());
  std::printf(
      "sulci_bench: %d x %d x %d nodes, %.0f tetrahedra, median of %d repeats of %d steps\n", nx,
      ny, nz, tets, repeats, steps);
  std::printf("%-34s %8s %14s\n", "benchmark", "threads", "ns/tet/step");
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const double force = median_seconds(repeats, [&] {
      for (int i = 0; i < steps; ++i) sim.evaluate_forces();
    });
    const double step = median_seconds(repeats, [&] { sim.advance(steps); });
    const double fast_force = median_seconds(repeats, [&] {
      for (int i = 0; i < steps; ++i) {
        std::fill(f.begin(), f.end(), 0.0);
        kernel.add_forces(fast.state().x.data(), f.data());
      }
    });
    const double fast_step = median_seconds(repeats, [&] { fast.advance(steps); });
    const double viscous_step = median_seconds(repeats, [&] { viscous.advance(steps); });
    const double viscous_fast_step = median_seconds(repeats, [&] { viscous_fast.advance(steps); });
    std::printf("%-34s %8d %14.2f\n", "force pass, reference (double)", threads,
                force / steps / tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "force pass, fast cube kernel", threads,
                fast_force / steps / tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "whole step, reference", threads, step / steps / tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "whole step, fast", threads, fast_step / steps / tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "whole step, reference, eta 0.5", threads,
                viscous_step / steps / tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "whole step, fast, eta 0.5", threads,
                viscous_fast_step / steps / tets * 1e9);
  }
  std::printf("fast kernel's own storage: %.1f bytes per tetrahedron\n", kernel.bytes_per_tet());
  return 0;
}
