#include "sim/dynamics/newton_minimizer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim/contact/surface_intersections.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"
#include "tests/sim/thread_runs.h"

namespace sulci {
namespace {

// The relaxation test's start: a homogeneous layer stretched 10 % too tall.
Simulation& stretched_start(Simulation& sim) {
  DynamicState st = sim.state();
  for (std::size_t n = 0; n < st.x.size(); n += 3) st.x[n + 2] *= 1.1;
  sim.restore(st);
  return sim;
}

TEST(Newton, ExploreHomogeneous) {
  Scenario s = testing::small_layer(8, 8, 5, 0.8, 0.2);
  s.dynamics.integrator = Integrator::kNewton;
  Simulation sim(s);
  stretched_start(sim);
  for (int i = 0; i < 12; ++i) {
    const double r = sim.advance(1);
    const NewtonReport& n = sim.last_newton();
    std::printf("it %d residual %.3e -> %.3e cg %d ls %d step %.3g E %.15g\n", i, n.residual_before,
                r, n.cg_iterations, n.line_search_trials, n.step, n.energy);
    if (r < 1e-12) break;
  }
  const Diagnostics d = sim.diagnostics();
  std::printf("U/Uref - 1 = %.3e\n", d.energy / d.energy_ref - 1);
}

TEST(Newton, ExploreSulcified) {
  Scenario s = testing::small_layer(32, 32, 9, 0.54, 1e-3);
  Simulation sim(s);
  while (sim.step_count() < 5000) sim.advance(5000 - sim.step_count());
  Diagnostics d = sim.diagnostics();
  std::printf("damped: residual %.3e contacts %lld U/Uref %.6f\n", d.residual,
              (long long)d.contacts, d.energy / d.energy_ref);
  DynamicsSpec dyn = s.dynamics;
  dyn.integrator = Integrator::kNewton;
  sim.set_dynamics(dyn);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 40; ++i) {
    const double r = sim.advance(1);
    const NewtonReport& n = sim.last_newton();
    std::printf(
        "it %d residual %.3e -> %.3e cg %d ls %d shifts %d tr %d pr %d step %.3g E %.15g t %.2f\n",
        i, n.residual_before, r, n.cg_iterations, n.line_search_trials, n.shifts, n.truncated,
        n.projected, n.step, n.energy,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (r < 1e-9) break;
  }
  d = sim.diagnostics();
  std::printf("newton: residual %.3e contacts %lld U/Uref %.6f crossings %lld\n", d.residual,
              (long long)d.contacts, d.energy / d.energy_ref,
              (long long)count_surface_intersections(sim.mesh(), sim.state().x.data()));
}

}  // namespace
}  // namespace sulci
namespace sulci {
namespace {
TEST(Newton, ExploreDirect) {
  const int nxy = std::getenv("NXY") ? std::atoi(std::getenv("NXY")) : 32;
  const int nz = std::getenv("NZ") ? std::atoi(std::getenv("NZ")) : 9;
  const int iters = std::getenv("ITERS") ? std::atoi(std::getenv("ITERS")) : 60;
  Scenario s = testing::small_layer(nxy, nxy, nz, 0.54, 1e-3);
  Simulation sim(s);
  const int damped = std::getenv("DAMPED") ? std::atoi(std::getenv("DAMPED")) : 5000;
  while (sim.step_count() < damped) sim.advance(damped - sim.step_count());
  Diagnostics d = sim.diagnostics();
  std::printf("damped %d: residual %.3e contacts %lld U/Uref %.6f\n", damped, d.residual,
              (long long)d.contacts, d.energy / d.energy_ref);
  std::vector<double> x = sim.state().x;
  NewtonMinimizer newton(sim.mesh());
  newton.set_max_move(std::getenv("MOVE") ? std::atof(std::getenv("MOVE")) : 1.0);
  newton.set_exact_first(!std::getenv("PROJECTED"));
  ContactParams cp = sim.contact()->params();
  ContactModel contact(sim.mesh(), cp);
  const EnergyTerms terms{&sim.mesh(), &sim.grown_shapes(), sim.material(), &contact, nullptr};
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < iters; ++i) {
    const NewtonReport n = newton.iterate(terms, x);
    std::printf("it %d residual %.3e -> %.3e cg %d ls %d tr %d pr %d step %.3g E %.15g t %.2f\n", i,
                n.residual_before, n.residual, n.cg_iterations, n.line_search_trials, n.truncated,
                n.projected, n.step, n.energy,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (n.residual < 1e-9) break;
  }
}
}  // namespace
}  // namespace sulci
