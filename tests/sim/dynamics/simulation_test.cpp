#include "sim/dynamics/simulation.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "sim/core/homogeneous_state.h"
#include "sim/io/checkpoint.h"
#include "tests/sim/mesh_checks.h"
#include "tests/sim/test_scenarios.h"
#include "tests/sim/thread_runs.h"

namespace sulci {
namespace {

using testing::small_layer;

double max_free_force(Simulation& sim) {
  const auto& f = sim.evaluate_forces();
  double m = 0.0;
  for (std::size_t i = 3 * std::size_t(sim.mesh().first_free_node()); i < f.size(); ++i)
    m = std::max(m, std::abs(f[i]));
  return m;
}

TEST(Simulation, StressFreeStateHasZeroEnergyAndForce) {
  Simulation sim(small_layer(8, 8, 4, 1.0, 0.0));
  const Diagnostics d = sim.diagnostics();
  EXPECT_NEAR(d.energy, 0.0, 1e-12);
  EXPECT_NEAR(d.energy_ref, 0.0, 1e-12);
  EXPECT_LT(max_free_force(sim), 1e-13);
  EXPECT_EQ(d.inverted, 0);
}

TEST(Simulation, HomogeneousStateIsInEquilibriumWithTheAnalyticEnergy) {
  for (double K : {2.0, 30.0, 300.0})
    for (auto [lx, ly] : {std::pair{0.54, 0.54}, {0.7, 0.9}, {0.6, 1.0}, {1.1, 0.8}}) {
      Scenario s = small_layer(8, 6, 5, 1.0, 0.0);
      s.material.K = K;
      s.load.lambda_x = lx;
      s.load.lambda_y = ly;
      Simulation sim(s);
      const Diagnostics d = sim.diagnostics();
      const NeoHookean mat{1.0, K};
      const double volume = 8.0 * 6.0 * 4.0 / (lx * ly);
      EXPECT_NEAR(d.energy / (homogeneous_energy_density(mat, lx, ly) * volume), 1.0, 1e-9)
          << "K " << K << " lambda " << lx << "," << ly;
      EXPECT_NEAR(d.energy / d.energy_ref, 1.0, 1e-9);
      EXPECT_LT(max_free_force(sim), 1e-9 * K) << "K " << K;
    }
}

// Residuals of 1e-8 are below the fast pass's single-precision force error
// (about 1e-5): these integrator tests step with the reference pass, as a
// protocol stage does by itself at such a tolerance (ProtocolRunner tests).
TEST(Simulation, LayerReleasedFromNonEquilibriumRelaxesToReferenceEnergy) {
  Scenario s = small_layer(8, 8, 5, 0.8, 0.2);
  s.dynamics.kernel = ForceKernel::kReference;
  Simulation sim(s);
  // Start away from equilibrium: the whole layer too thick, the surface rough.
  DynamicState st = sim.state();
  for (std::size_t n = 0; n < st.x.size(); n += 3) st.x[n + 2] *= 1.1;
  sim.restore(st);
  const Diagnostics start = sim.diagnostics();
  ASSERT_GT(start.energy / start.energy_ref, 1.01);
  double residual = 1.0;
  for (int i = 0; i < 40 && residual > 1e-9; ++i) residual = sim.advance(500);
  const Diagnostics end = sim.diagnostics();
  EXPECT_LT(end.residual, 1e-8);
  EXPECT_NEAR(end.energy / end.energy_ref, 1.0, 1e-8);
}

TEST(Simulation, MeshForcesAreMinusGradientOfTotalEnergyAcrossTheSeam) {
  Simulation sim(small_layer(6, 6, 4, 0.7, 0.3));
  const auto& m = sim.mesh();
  // Nodes on the x and y seams, an interior node and a surface corner.
  testing::expect_forces_are_minus_energy_gradient(
      sim,
      {m.node_index(0, 2, 1), m.node_index(5, 0, 2), m.node_index(2, 3, 1), m.node_index(5, 5, 3)});
}

// Runs `steps` and returns the positions.
std::vector<double> run_from(const Scenario& s, const DynamicState& start, int steps) {
  Simulation sim(s);
  sim.restore(start);
  sim.advance(steps);
  return sim.state().x;
}

// The symmetry holds to round-off: double precision in the reference pass,
// single precision in the fast one (the default).
struct KernelBound {
  ForceKernel kernel;
  double bound;
};
constexpr KernelBound kKernelBounds[] = {{ForceKernel::kReference, 1e-10},
                                         {ForceKernel::kFast, 1e-5}};

TEST(Simulation, PerturbationShiftedByWholeCellsGivesTheShiftedResult) {
  for (const KernelBound kb : kKernelBounds) {
    const int nx = 8, ny = 6, nz = 4, si = 2, sj = 4;  // an even shift maps the split onto itself
    Scenario s = small_layer(nx, ny, nz, 0.6, 0.05);
    s.dynamics.kernel = kb.kernel;
    Simulation a(s);
    const DynamicState sa = a.state();
    DynamicState sb = sa;
    const TetMesh& m = a.mesh();
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int from = m.node_index((i - si + nx) % nx, (j - sj + ny) % ny, k);
          const int to = m.node_index(i, j, k);
          sb.x[3 * to + 0] = sa.x[3 * from + 0] + si - (i < si ? m.box_x : 0.0);
          sb.x[3 * to + 1] = sa.x[3 * from + 1] + sj - (j < sj ? m.box_y : 0.0);
          sb.x[3 * to + 2] = sa.x[3 * from + 2];
        }
    const auto xa = run_from(s, sa, 300), xb = run_from(s, sb, 300);
    double worst = 0.0, moved = 0.0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int from = m.node_index((i - si + nx) % nx, (j - sj + ny) % ny, k);
          const int to = m.node_index(i, j, k);
          worst = std::max(worst, std::abs(xb[3 * to + 2] - xa[3 * from + 2]));
          worst = std::max(worst,
                           std::abs(xb[3 * to] - (xa[3 * from] + si - (i < si ? m.box_x : 0.0))));
          moved = std::max(moved, std::abs(xa[3 * from + 2] - sa.x[3 * from + 2]));
        }
    EXPECT_GT(moved, 1e-4) << "the layer must have moved for the test to mean anything";
    EXPECT_LT(worst, kb.bound) << mode_name(kb.kernel);
  }
}

TEST(Simulation, MirroredPerturbationGivesTheMirroredResult) {
  for (const KernelBound kb : kKernelBounds) {
    const int nx = 8, ny = 6, nz = 4;
    Scenario s = small_layer(nx, ny, nz, 0.6, 0.05);
    s.dynamics.kernel = kb.kernel;
    Simulation a(s);
    const TetMesh& m = a.mesh();
    const DynamicState sa = a.state();
    for (int axis = 0; axis < 2; ++axis) {
      const int n_axis = axis == 0 ? nx : ny;
      const double box = axis == 0 ? m.box_x : m.box_y;
      auto mirror = [&](int i, int j, int k) {
        return axis == 0 ? m.node_index((nx - i) % nx, j, k) : m.node_index(i, (ny - j) % ny, k);
      };
      DynamicState sb = sa;
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const int from = m.node_index(i, j, k), to = mirror(i, j, k);
            const int c = axis == 0 ? i : j;
            for (int d = 0; d < 3; ++d) sb.x[3 * to + d] = sa.x[3 * from + d];
            sb.x[3 * to + axis] = (c == 0 ? 0.0 : box) - sa.x[3 * from + axis];
          }
      const auto xa = run_from(s, sa, 300), xb = run_from(s, sb, 300);
      double worst = 0.0;
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const int from = m.node_index(i, j, k), to = mirror(i, j, k);
            const int c = axis == 0 ? i : j;
            worst = std::max(worst, std::abs(xb[3 * to + 2] - xa[3 * from + 2]));
            worst = std::max(
                worst, std::abs(xb[3 * to + axis] - ((c == 0 ? 0.0 : box) - xa[3 * from + axis])));
          }
      EXPECT_LT(worst, kb.bound) << mode_name(kb.kernel) << " axis " << axis << " (n = " << n_axis
                                 << ")";
    }
  }
}

TEST(Simulation, OneAndTwoThreadsGiveBitIdenticalResults) {
  Scenario s = small_layer(16, 12, 5, 0.54, 1e-2);
  s.material.eta = 0.5;
  const testing::ThreadRun one = testing::run_with_threads(s, 1, 200),
                           two = testing::run_with_threads(s, 2, 200);
  const std::vector<double>&x1 = one.state.x, &x2 = two.state.x;
  const Diagnostics &d1 = one.diagnostics, &d2 = two.diagnostics;
  ASSERT_EQ(x1.size(), x2.size());
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), x1.size() * sizeof(double)), 0);
  EXPECT_EQ(d1.energy, d2.energy);
  EXPECT_EQ(d1.kinetic, d2.kinetic);
  EXPECT_EQ(d1.residual, d2.residual);
}

TEST(Simulation, SameSeedSameFieldOtherSeedOtherField) {
  Scenario s = small_layer(8, 8, 3, 0.54);
  const auto x1 = Simulation(s).state().x;
  const auto x2 = Simulation(s).state().x;
  s.perturbation.seed = 6;
  const auto x3 = Simulation(s).state().x;
  EXPECT_EQ(x1, x2);
  EXPECT_NE(x1, x3);
  // The perturbation touches only the surface, within the amplitude.
  Scenario flat = s;
  flat.perturbation.amplitude = 0.0;
  Simulation f(flat);
  double biggest = 0.0;
  for (std::size_t n = 0; n < x3.size(); n += 3) {
    const double dz = std::abs(x3[n + 2] - f.state().x[n + 2]);
    if (int(n / 3) < f.mesh().first_surface_node()) {
      EXPECT_EQ(dz, 0.0);
    }
    biggest = std::max(biggest, dz);
  }
  EXPECT_LE(biggest, 1e-3);
  EXPECT_GT(biggest, 5e-4);
}

TEST(Simulation, ChangingStretchLiveMovesTheEquilibrium) {
  Simulation sim(small_layer(8, 8, 4, 0.8, 0.0));
  const double u08 = sim.reference_energy();
  sim.set_stretch(0.6, 0.7);
  EXPECT_GT(sim.reference_energy(), u08);
  EXPECT_GT(max_free_force(sim), 1e-3) << "old positions are out of equilibrium at the new stretch";
  sim.reset_homogeneous(false);
  EXPECT_LT(max_free_force(sim), 1e-9 * 30);
}

// Root-mean-square height of the free surface about its mean.
double surface_roughness(const Simulation& sim) {
  const auto& x = sim.state().x;
  double mean = 0.0, var = 0.0;
  const int n0 = sim.mesh().first_surface_node(), n1 = sim.mesh().num_nodes();
  for (int n = n0; n < n1; ++n) mean += x[3 * n + 2];
  mean /= (n1 - n0);
  for (int n = n0; n < n1; ++n) var += (x[3 * n + 2] - mean) * (x[3 * n + 2] - mean);
  return std::sqrt(var / (n1 - n0));
}

TEST(Simulation, RoughnessGrowsPastTheBiotPointAndDecaysBeforeIt) {
  // lambda = 0.54 is far past Biot (lambda^1.5 = 0.544 at lambda = 0.666):
  // the random surface must roughen and lower the energy below U_ref. At
  // lambda = 0.8 the same layer must flatten.
  for (double lambda : {0.54, 0.8}) {
    Simulation sim(small_layer(24, 24, 7, lambda, 1e-3));
    sim.advance(400);  // mesh-scale noise dies out first
    const double r0 = surface_roughness(sim);
    sim.advance(1200);
    const double r1 = surface_roughness(sim);
    const Diagnostics d = sim.diagnostics();
    if (lambda < 0.6) {
      EXPECT_GT(r1, 5.0 * r0);
      EXPECT_LT(d.energy, d.energy_ref);
    } else {
      EXPECT_LT(r1, 0.5 * r0);
    }
  }
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

TEST(SimulationFaults, AbsurdTimeStepIsRolledBackAndHalvedUntilStable) {
  Scenario s = testing::small_layer(16, 16, 5, 0.6, 0.05);
  s.dynamics.dt_factor = 10.0;  // about 3x past the explicit scheme's stability limit
  Simulation sim(s);
  // Each rollback returns early; the caller goes on from the good state.
  for (int calls = 0; sim.step_count() < 1500 && calls < 100; ++calls)
    sim.advance(1500 - sim.step_count());
  ASSERT_FALSE(sim.faults().empty());
  EXPECT_LE(sim.state().dt_scale, 0.5);
  EXPECT_GE(sim.state().dt_scale, Simulation::kSmallestDtScale);
  EXPECT_EQ(sim.step_count(), 1500);
  EXPECT_TRUE(all_finite(sim.state().x));
  const Diagnostics d = sim.diagnostics();
  EXPECT_EQ(d.inverted, 0);
  EXPECT_TRUE(std::isfinite(d.energy));
  EXPECT_EQ(d.recoveries, std::int64_t(sim.faults().size()));
  EXPECT_DOUBLE_EQ(d.dt, 10.0 * 0.1 / std::sqrt(30.0) * sim.state().dt_scale);
  for (const FaultEvent& f : sim.faults()) EXPECT_LT(f.rolled_back_to, f.step);
}

TEST(SimulationFaults, PersistentInversionStopsWithTheLastGoodStateKept) {
  Simulation sim(testing::small_layer(8, 8, 4, 0.8, 0.0));
  DynamicState st = sim.state();
  const int n = sim.mesh().node_index(3, 3, 3);
  st.x[3 * n + 2] -= 3.0;  // push a surface node through the layer below it
  sim.restore(st);
  // Each call rolls back once and returns; the sixth halving is refused.
  EXPECT_THROW(for (int i = 0; i < 10; ++i) sim.advance(100), SimulationFault);
  EXPECT_EQ(sim.faults().size(), 6u);  // 1/2 ... 1/64
  EXPECT_TRUE(all_finite(sim.state().x));
  // Given up, the simulation holds the last good state, not the faulty one.
  EXPECT_EQ(sim.step_count(), sim.last_good().step);
  EXPECT_EQ(sim.state().x, sim.last_good().x);
}

// A fault rolls back to the last good state, which may predate the step a
// run was stopped at: restored with its rollback target, the run goes on
// bit for bit as the uninterrupted one, rollbacks included.
TEST(SimulationFaults, RestoredWithItsRollbackTargetARunRollsBackAsTheUninterruptedOne) {
  Scenario s = testing::small_layer(16, 16, 5, 0.6, 0.05);
  s.dynamics.dt_factor = 10.0;
  const std::int64_t end = 1200;
  auto run_to = [](Simulation& sim, std::int64_t step) {
    for (int calls = 0; sim.step_count() < step && calls < 200; ++calls)
      sim.advance(step - sim.step_count());
  };
  Simulation straight(s);
  run_to(straight, end);
  // Split just before a fault whose rollback target lies before the split.
  std::int64_t split = -1;
  for (const FaultEvent& f : straight.faults())
    if (f.step - 1 > f.rolled_back_to) {
      split = f.step - 1;
      break;
    }
  ASSERT_GT(split, 0) << "no fault after its last good state";
  Simulation first(s);
  run_to(first, split);
  ASSERT_EQ(first.step_count(), split);
  ASSERT_LT(first.last_good().step, split);
  const Checkpoint c = decode_checkpoint(
      encode_checkpoint(first.scenario(), first.state(), first.last_good()), "memory");
  EXPECT_EQ(c.last_good.step, first.last_good().step);
  Simulation resumed(c.scenario);
  resumed.restore(c.state, &c.last_good);
  run_to(resumed, end);
  EXPECT_EQ(resumed.state().x, straight.state().x);
  EXPECT_EQ(resumed.state().dt_scale, straight.state().dt_scale);
  // Without the target it rolls back to the split, the eve of the fault,
  // and goes another way (here it cannot recover at all).
  Simulation forgetful(c.scenario);
  forgetful.restore(c.state);
  bool same = false;
  try {
    run_to(forgetful, end);
    same = forgetful.state().x == straight.state().x;
  } catch (const SimulationFault&) {
  }
  EXPECT_FALSE(same);
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

// Steps until the residual falls below tol (or the cap), from the relaxation
// test's non-equilibrium start.
std::pair<std::int64_t, double> steps_to_relax(Integrator integrator, double tol) {
  Scenario s = testing::small_layer(8, 8, 5, 0.8, 0.2);
  s.dynamics.integrator = integrator;
  s.dynamics.kernel = ForceKernel::kReference;  // a tolerance below the fast pass's error
  Simulation sim(s);
  DynamicState st = sim.state();
  for (std::size_t n = 0; n < st.x.size(); n += 3) st.x[n + 2] *= 1.1;
  sim.restore(st);
  double residual = 1.0;
  while (residual > tol && sim.step_count() < 40000) residual = sim.advance(1);
  const Diagnostics d = sim.diagnostics();
  return {sim.step_count(), d.energy / d.energy_ref};
}

TEST(Fire, RelaxesToTheSameEnergyInFarFewerSteps) {
  const auto [damped_steps, damped_energy] = steps_to_relax(Integrator::kDamped, 1e-7);
  const auto [fire_steps, fire_energy] = steps_to_relax(Integrator::kFire, 1e-7);
  EXPECT_LT(damped_steps, 40000);
  EXPECT_LT(fire_steps * 3, damped_steps) << "FIRE " << fire_steps << " vs damped " << damped_steps;
  EXPECT_NEAR(fire_energy, 1.0, 1e-8);
  EXPECT_NEAR(damped_energy, 1.0, 1e-8);
}

TEST(Fire, OneAndTwoThreadsGiveBitIdenticalResultsAndResumeExactly) {
  Scenario s = testing::small_layer(16, 12, 5, 0.54, 1e-2);
  s.dynamics.integrator = Integrator::kFire;
  const DynamicState a = testing::run_with_threads(s, 1, 300).state,
                     b = testing::run_with_threads(s, 2, 300).state;
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.fire_dt_ratio, b.fire_dt_ratio);
  EXPECT_GT(a.fire_dt_ratio, 1.0) << "FIRE should have grown its step on this smooth start";
  Simulation resumed(s), straight(s);
  straight.advance(300);
  resumed.advance(150);
  Simulation copy(s);
  copy.restore(resumed.state());
  copy.advance(150);
  EXPECT_EQ(copy.state().x, straight.state().x);
}

}  // namespace
}  // namespace sulci

namespace sulci {
namespace {

// The state owns the stretch: new parameters keep it and the positions;
// a material change re-derives the time step and nothing of the state.
TEST(LiveChanges, ParametersKeepTheStateAndItsStretch) {
  Simulation sim(testing::small_layer(8, 8, 5, 0.7, 0.01));
  sim.advance(20);
  sim.set_stretch(0.65, 0.66);
  const DynamicState before = sim.state();
  Scenario next = sim.scenario();
  next.dynamics.gamma = 2.0;
  next.load.lambda_x = next.load.lambda_y = 0.9;  // only where a run starts
  sim.update_parameters(next);
  EXPECT_EQ(sim.state().lambda_x, 0.65);
  EXPECT_EQ(sim.state().lambda_y, 0.66);
  MaterialSpec m = sim.scenario().material;
  m.K = 50.0;
  sim.set_material(m);
  EXPECT_DOUBLE_EQ(sim.dt(), 0.1 / std::sqrt(50.0));
  EXPECT_EQ(sim.state().x, before.x);
  EXPECT_EQ(sim.state().step, before.step);
  EXPECT_EQ(sim.scenario().material.K, 50.0);
  DynamicsSpec d = sim.scenario().dynamics;
  d.integrator = Integrator::kFire;
  sim.set_dynamics(d);
  EXPECT_EQ(sim.scenario().dynamics.integrator, Integrator::kFire);
  EXPECT_EQ(sim.state().x, before.x);
  // A stiffer material keeps the contact lists (their distances are the same).
  sim.advance(1);
  const std::int64_t rebuilds = sim.contact()->rebuilds();
  m.K = 40.0;
  sim.set_material(m);
  sim.advance(1);
  EXPECT_EQ(sim.contact()->rebuilds(), rebuilds);
}

TEST(LiveChanges, OutOfRangeValuesAreRefusedAndLeaveTheSimulationAsItWas) {
  Simulation sim(testing::small_layer(8, 8, 5, 0.7));
  for (const double bad : {0.0, -0.5, 4.5, std::nan("")})
    EXPECT_THROW(sim.set_stretch(bad, 0.7), ScenarioError) << bad;
  EXPECT_EQ(sim.state().lambda_x, 0.7);
  MaterialSpec m = sim.scenario().material;
  m.K = -1.0;
  EXPECT_THROW(sim.set_material(m), ScenarioError);
  EXPECT_EQ(sim.scenario().material.K, 30.0);
  Scenario other = sim.scenario();
  other.mesh.nz = 7;
  EXPECT_THROW(sim.update_parameters(other), ScenarioError);
}

}  // namespace
}  // namespace sulci
