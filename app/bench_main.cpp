// sulci_bench: nanoseconds per tetrahedron per step of the force pass and of
// a whole step, with 1 and 2 threads, median of repeats. A benchmark, not a test.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/bench_contact_gaps.h"
#include "app/bench_hessian_spectrum.h"
#include "app/bench_newton_products.h"
#include "app/bench_state.h"
#include "app/bench_timing.h"
#include "sim/analysis/sulcus_analysis.h"
#include "sim/dynamics/simulation.h"
#include "sim/elastic/cube_kernel.h"
#include "sim/io/checkpoint.h"

namespace {

using sulci_bench::median_seconds;

// Contact cost on a saved (sulcified) state: the broad phase, the pair
// evaluation and a whole step, beside the elastic pass.
int bench_contact(const std::string& path, int repeats, int steps) {
  sulci::Checkpoint c;
  if (!sulci_bench::read_state(path, c)) return 2;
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

// Wall seconds and force-pass equivalents each minimiser needs to bring one
// start below residuals of 1e-3 and 1e-6 mu a^2, 2 threads, each cut off at
// `cap` seconds. FIRE's and the damped dynamics' residuals are confirmed in
// double precision (as a protocol stage does) whenever a step's own falls
// below the target.
void relax_rows(const char* name, const sulci::Scenario& base, const sulci::DynamicState& start,
                double cap) {
  omp_set_num_threads(2);
  sulci::Scenario probe = base;
  probe.dynamics.integrator = sulci::Integrator::kNewton;
  sulci::Simulation timing(probe);
  timing.restore(start);
  const double pass = median_seconds(5, [&] { timing.evaluate_forces(); });
  const sulci::Diagnostics d0 = timing.diagnostics();
  std::printf(
      "\n%s: %d x %d x %d nodes, %lld contacts, residual %.3g, U/U_ref %.6f; one double "
      "force pass %.1f ms; cut off at %.0f s\n",
      name, timing.mesh().nx, timing.mesh().ny, timing.mesh().nz,
      static_cast<long long>(d0.contacts), d0.residual, d0.energy / d0.energy_ref, pass * 1e3, cap);
  std::printf("%-8s %10s %10s %10s %12s %10s %10s %12s %12s\n", "method", "steps", "s to 1e-3",
              "passes", "steps", "s to 1e-6", "passes", "CG/iter", "U/U_ref");
  // SULCI_BENCH_METHODS (e.g. "newton,fire") runs a subset while iterating.
  const char* methods = std::getenv("SULCI_BENCH_METHODS");
  // SULCI_BENCH_VERBOSE prints each Newton iteration.
  const bool verbose = std::getenv("SULCI_BENCH_VERBOSE") != nullptr;
  for (const sulci::Integrator integrator :
       {sulci::Integrator::kNewton, sulci::Integrator::kFire, sulci::Integrator::kDamped}) {
    if (methods && !std::string(methods).empty() &&
        std::string(methods).find(sulci::mode_name(integrator)) == std::string::npos)
      continue;
    sulci::Scenario s = base;
    s.dynamics.integrator = integrator;
    sulci::Simulation sim(s);
    sim.restore(start);
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    const double targets[2] = {1e-3, 1e-6};
    double seconds[2] = {-1, -1};
    std::int64_t steps[2] = {-1, -1};
    std::int64_t cg = 0, iterations = 0;
    double assemble = 0.0, solve = 0.0, search = 0.0;
    const bool newton = integrator == sulci::Integrator::kNewton;
    for (int t = 0; t < 2 && elapsed() < cap;) {
      const double r = sim.advance(1);
      if (newton) {
        const sulci::NewtonReport& nr = sim.last_newton();
        cg += nr.cg_iterations;
        assemble += nr.assemble_seconds;
        solve += nr.solve_seconds;
        search += nr.search_seconds;
        ++iterations;
        if (verbose)
          std::printf(
              "  it %4lld t %6.1f E %.8f r %9.3g -> %9.3g cg %4d trials %2d step %.3g%s%s\n",
              static_cast<long long>(iterations), elapsed(), nr.energy, nr.residual_before,
              nr.residual, nr.cg_iterations, nr.line_search_trials, nr.step,
              nr.truncated ? " truncated" : "", nr.projected ? " projected" : "");
      }
      const bool below = r <= targets[t] && (newton || sim.diagnostics().residual <= targets[t]);
      if (!below) continue;
      seconds[t] = elapsed();
      steps[t] = sim.step_count();
      ++t;
      if (t < 2 && newton && r <= targets[t]) {
        seconds[t] = seconds[t - 1];
        steps[t] = steps[t - 1];
        ++t;
      }
    }
    const sulci::Diagnostics d = sim.diagnostics();
    auto cell = [](double v, const char* fmt) {
      char b[32];
      if (v < 0)
        std::snprintf(b, sizeof b, "%s", "cut off");
      else
        std::snprintf(b, sizeof b, fmt, v);
      return std::string(b);
    };
    std::printf(
        "%-8s %10s %10s %10s %12s %10s %10s %12s %12.6f\n", sulci::mode_name(integrator).c_str(),
        cell(double(steps[0]), "%.0f").c_str(), cell(seconds[0], "%.1f").c_str(),
        cell(seconds[0] < 0 ? -1 : seconds[0] / pass, "%.0f").c_str(),
        cell(double(steps[1]), "%.0f").c_str(), cell(seconds[1], "%.1f").c_str(),
        cell(seconds[1] < 0 ? -1 : seconds[1] / pass, "%.0f").c_str(),
        newton ? cell(double(cg) / double(std::max<std::int64_t>(iterations, 1)), "%.1f").c_str()
               : "-",
        d.energy / d.energy_ref);
    if (newton)
      std::printf(
          "%-8s %lld iterations: %.1f s assembling, %.1f s in CG, %.1f s in line searches\n", "",
          static_cast<long long>(iterations), assemble, solve, search);
    if (seconds[1] < 0)
      std::printf("%-8s cut off at %.0f s (step %lld) with residual %.3g\n", "", elapsed(),
                  static_cast<long long>(sim.step_count()), d.residual);
    std::fflush(stdout);
  }
}

// The two starts: the default scenario's state at step 6000
// (sulcified) and a 24 x 24 x 41 layer at lambda 0.8 thickened by 10 % with
// its surface roughened by 0.2 a (where the flat state is the minimum).
int bench_relax(double cap, const std::string& only) {
  std::printf(
      "sulci_bench --relax: wall seconds (2 threads) and force-pass equivalents to reach a "
      "largest nodal force of 1e-3 and 1e-6 mu a^2\n");
  if (only.empty() || only == "default") {
    // SULCI_BENCH_STATE names a checkpoint of the grown state: read where
    // it exists, written where not (growing it takes a minute).
    sulci::Scenario s;
    const char* cache = std::getenv("SULCI_BENCH_STATE");
    sulci::DynamicState start;
    bool cached = false;
    if (cache && *cache) {
      try {
        const sulci::Checkpoint c = sulci::load_checkpoint(cache);
        start = c.state;
        cached = start.step == 6000;
      } catch (const std::exception&) {
      }
    }
    if (!cached) {
      sulci::Simulation grow(s);
      omp_set_num_threads(2);
      while (grow.step_count() < 6000) grow.advance(6000 - grow.step_count());
      start = grow.state();
      if (cache && *cache) sulci::save_checkpoint(cache, grow);
    }
    relax_rows("default scenario at step 6000", s, start, cap);
  }
  if (only.empty() || only == "thick") {
    sulci::Scenario s;
    s.mesh.nx = s.mesh.ny = 24;
    s.mesh.nz = 41;
    s.load.lambda_x = s.load.lambda_y = 0.8;
    s.perturbation.amplitude = 0.2;
    sulci::Simulation sim(s);
    sulci::DynamicState st = sim.state();
    for (std::size_t n = 2; n < st.x.size(); n += 3) st.x[n] *= 1.1;
    relax_rows("24 x 24 x 41 at lambda 0.8, thickened 10 %, roughened 0.2 a", s, st, cap);
  }
  return 0;
}

// Newton and CG iterations per Newton step as the lattice is refined: the
// thickened, roughened layer at lambda 0.8 with h = 6, 12 and 24 a
// (nx = ny = 4 h / a), relaxed to 1e-8.
int bench_scaling() {
  std::printf(
      "sulci_bench --relax-scaling: lambda 0.8, thickened 10 %%, roughened 0.2 a, box 4h x "
      "4h, Newton to 1e-8, 2 threads\n");
  std::printf("%-6s %16s %8s %12s %12s %10s\n", "h/a", "nodes", "levels", "Newton its", "CG/its",
              "seconds");
  omp_set_num_threads(2);
  for (const int h : {6, 12, 24}) {
    sulci::Scenario s;
    s.mesh.nx = s.mesh.ny = 4 * h;
    s.mesh.nz = h + 1;
    s.load.lambda_x = s.load.lambda_y = 0.8;
    s.perturbation.amplitude = 0.2;
    s.dynamics.integrator = sulci::Integrator::kNewton;
    sulci::Simulation sim(s);
    sulci::DynamicState st = sim.state();
    for (std::size_t n = 2; n < st.x.size(); n += 3) st.x[n] *= 1.1;
    sim.restore(st);
    const auto t0 = std::chrono::steady_clock::now();
    std::int64_t cg = 0;
    double r = 1.0;
    while (r > 1e-8 && sim.step_count() < 100) {
      r = sim.advance(1);
      cg += sim.last_newton().cg_iterations;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const sulci::NewtonMinimizer probe(sim.mesh());
    char nodes[32];
    std::snprintf(nodes, sizeof nodes, "%lldx%lldx%lld", static_cast<long long>(s.mesh.nx),
                  static_cast<long long>(s.mesh.ny), static_cast<long long>(s.mesh.nz));
    std::printf("%-6d %16s %8d %12lld %12.1f %10.1f\n", h, nodes, probe.levels(),
                static_cast<long long>(sim.step_count()),
                double(cg) / double(std::max<std::int64_t>(sim.step_count(), 1)), seconds);
    std::fflush(stdout);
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
    // sulci_bench --relax [CAP_SECONDS] [default|thick]
    const double cap = argc >= 3 ? std::atof(argv[2]) : 600.0;
    const std::string only = argc >= 4 ? argv[3] : "";
    if (!(cap > 0.0) || (!only.empty() && only != "default" && only != "thick")) {
      std::fprintf(stderr, "usage: sulci_bench --relax [CAP_SECONDS] [default|thick]\n");
      return 2;
    }
    return bench_relax(cap, only);
  }
  if (argc >= 2 && std::string(argv[1]) == "--relax-from") {
    // sulci_bench --relax-from STATE.ckpt [CAP_SECONDS]: any saved state, with
    // its own scenario (SULCI_BENCH_METHODS and SULCI_BENCH_VERBOSE apply).
    const double cap = argc >= 4 ? std::atof(argv[3]) : 600.0;
    if (argc < 3 || argc > 4 || !(cap > 0.0)) {
      std::fprintf(stderr, "usage: sulci_bench --relax-from STATE.ckpt [CAP_SECONDS]\n");
      return 2;
    }
    try {
      const sulci::Checkpoint c = sulci::load_checkpoint(argv[2]);
      relax_rows(argv[2], c.scenario, c.state, cap);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sulci_bench: %s\n", e.what());
      return 2;
    }
    return 0;
  }
  if (argc >= 2 && std::string(argv[1]) == "--relax-scaling") return bench_scaling();
  if (argc >= 2 && std::string(argv[1]) == "--hessian-spectrum") {
    // sulci_bench --hessian-spectrum STATE.ckpt [LANCZOS_STEPS]
    const int steps = argc >= 4 ? std::atoi(argv[3]) : 200;
    if (argc < 3 || argc > 4 || steps < 2 || steps > 2000) {
      std::fprintf(stderr,
                   "usage: sulci_bench --hessian-spectrum STATE.ckpt [LANCZOS_STEPS, 2 to 2000]\n");
      return 2;
    }
    return sulci_bench::bench_hessian_spectrum(argv[2], steps);
  }
  if (argc >= 2 && std::string(argv[1]) == "--contact-gaps") {
    // sulci_bench --contact-gaps STATE.ckpt
    if (argc != 3) {
      std::fprintf(stderr, "usage: sulci_bench --contact-gaps STATE.ckpt\n");
      return 2;
    }
    return sulci_bench::bench_contact_gaps(argv[2]);
  }
  if (argc >= 2 && std::string(argv[1]) == "--newton-products") {
    // sulci_bench --newton-products [REPEATS]
    const int repeats = argc >= 3 ? std::atoi(argv[2]) : 5;
    if (repeats < 1 || argc > 3) {
      std::fprintf(stderr, "usage: sulci_bench --newton-products [REPEATS]\n");
      return 2;
    }
    return sulci_bench::bench_newton_products(100, 100, 21, repeats);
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
  // The hexagonal prism lattice of about as many nodes (nx a multiple of
  // 3, ny even), both passes.
  sulci::Scenario sh = s;
  sh.mesh.kind = sulci::MeshKind::kHex;
  sh.mesh.nx = std::max(6, (nx + 1) / 3 * 3);
  sh.mesh.ny = std::max(4, ny / 2 * 2);
  sulci::Scenario shf = sh;
  shf.dynamics.kernel = sulci::ForceKernel::kFast;
  sulci::Simulation hex(sh), hex_fast(shf);
  sulci::CubeKernel prisms(hex_fast.mesh());
  prisms.set_shapes(hex_fast.grown_shapes(), hex_fast.material());
  std::vector<double> f(fast.state().x.size()), fh(hex_fast.state().x.size());
  const double tets = double(sim.mesh().tets.size()), hex_tets = double(hex.mesh().tets.size());
  std::printf(
      "sulci_bench: %d x %d x %d nodes, %.0f tetrahedra (hex: %d x %d x %d, %.0f), median of %d "
      "repeats of %d steps\n",
      nx, ny, nz, tets, int(sh.mesh.nx), int(sh.mesh.ny), nz, hex_tets, repeats, steps);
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
    const double hex_step = median_seconds(repeats, [&] { hex.advance(steps); });
    const double hex_fast_step = median_seconds(repeats, [&] { hex_fast.advance(steps); });
    const double prism_force = median_seconds(repeats, [&] {
      for (int i = 0; i < steps; ++i) prisms.set_forces(hex_fast.state().x.data(), fh.data());
    });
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
    std::printf("%-34s %8d %14.2f\n", "force pass, fast prism kernel (hex)", threads,
                prism_force / steps / hex_tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "whole step, hex, reference", threads,
                hex_step / steps / hex_tets * 1e9);
    std::printf("%-34s %8d %14.2f\n", "whole step, hex, fast", threads,
                hex_fast_step / steps / hex_tets * 1e9);
  }
  std::printf("fast kernel's own storage: %.1f bytes per tetrahedron\n", kernel.bytes_per_tet());
  return 0;
}
