#include "sim/protocol/protocol_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/analysis/sulcus_analysis.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

double ProtocolPoint::measure() const {
  return state.lambda_x * std::sqrt(state.lambda_y);
}

double lambda_y_for_ratio(double lambda_x, double ratio) {
  return 1.0 + ratio * (lambda_x - 1.0);
}

namespace {

// Increments of fixed size from `from` towards `to`, the last one landing on `to`.
void add_ramp(std::vector<ProtocolStage>& out, double from, double to, const ProtocolSpec& p) {
  // The work a scenario may ask for is bounded before any of it is done.
  const double stages = std::abs(to - from) / p.increment;
  if (!(stages <= double(kMaxProtocolStages)))
    throw ScenarioError(
        "protocol.increment = " + format_number(p.increment) + " makes " +
        (stages < 1e15 ? format_number(std::ceil(stages)) : std::string("over 1e15")) +
        " stages from lambda_x " + format_number(from) + " to " + format_number(to) +
        "; allowed: at most " + std::to_string(kMaxProtocolStages) +
        " stages, an increment of at least " +
        format_number(std::abs(to - from) / double(kMaxProtocolStages)));
  double l = from;
  while (std::abs(to - l) > 1e-12) {
    l = std::abs(to - l) <= p.increment * (1 + 1e-9) ? to : l + std::copysign(p.increment, to - l);
    out.push_back({l < from ? "load" : "unload", l, lambda_y_for_ratio(l, p.strain_ratio), false,
                   false, p.max_steps, 0, p.tolerance});
    from = l;
  }
}

}  // namespace

std::vector<ProtocolStage> protocol_stages(const Scenario& s) {
  const ProtocolSpec& p = s.protocol;
  const double l0 = s.load.lambda_x;
  std::vector<ProtocolStage> st;
  if (p.kind == ProtocolKind::kSteps) {
    st.push_back({"hold", l0, s.load.lambda_y, false, false,
                  std::numeric_limits<std::int64_t>::max(), 0, s.run.tolerance});
  } else if (p.kind == ProtocolKind::kRelax) {
    st.push_back({"relax", l0, s.load.lambda_y, false, false, p.max_steps, 0, p.tolerance});
  } else if (p.kind == ProtocolKind::kRamp || p.kind == ProtocolKind::kCycle) {
    const double ly0 = lambda_y_for_ratio(l0, p.strain_ratio);
    if (!(ly0 > 0.0))
      throw ScenarioError("protocol.strain_ratio = " + std::to_string(p.strain_ratio) +
                          " makes lambda_y <= 0 at load.lambda_x; allowed: lambda_y = 1 + ratio "
                          "(lambda_x - 1) > 0");
    const bool cycle = p.kind == ProtocolKind::kCycle;
    if (!cycle && std::abs(p.target - l0) < 1e-12)
      throw ScenarioError(
          "protocol.target = load.lambda_x: the ramp goes nowhere; allowed: any other lambda_x");
    if (cycle && !(p.turn < l0 && p.target > p.turn))
      throw ScenarioError(
          "a cycle loads from load.lambda_x down to protocol.turn, then unloads up to "
          "protocol.target; allowed: protocol.turn < load.lambda_x and protocol.target > "
          "protocol.turn");
    st.push_back({cycle ? "load" : "relax", l0, ly0, false, false, p.max_steps, 0, p.tolerance});
    if (!cycle) {
      // A ramp from a freshly perturbed layer: time for its sulci to form.
      st.back().min_steps = p.hold_steps;
      st.back().cap = std::max(p.max_steps, p.hold_steps);
    }
    if (cycle) {
      // Quasistatic loading relaxes the noise away and keeps the layer flat
      // past the Biot point; the turn seeds it again and holds long enough
      // for sulci to grow.
      add_ramp(st, l0, p.turn, p);
      st.back().min_steps = p.hold_steps;
      st.back().perturb = true;
      st.back().cap = std::max(p.max_steps, p.hold_steps);
      add_ramp(st, p.turn, p.target, p);
    } else {
      add_ramp(st, l0, p.target, p);
    }
  } else if (p.kind == ProtocolKind::kMold) {
    st.push_back({"mold", l0, s.load.lambda_y, true, true, p.mold_steps, 0, 0.0});
    st.push_back({"release", l0, s.load.lambda_y, false, false, p.max_steps, 0, p.tolerance});
    static_assert(int(StageIntegrator::kNewton) - 1 == int(Integrator::kNewton) &&
                  int(StageIntegrator::kDamped) - 1 == int(Integrator::kDamped));
    if (p.release_integrator != StageIntegrator::kSame)
      st.back().integrator = Integrator(int(p.release_integrator) - 1);
  }
  return st;
}

ProtocolRunner::ProtocolRunner(Simulation& sim, Start start)
    : stages_(protocol_stages(start == Start::kNow ? sim.scenario_at_current_stretch()
                                                   : sim.scenario())) {
  if (start == Start::kNow) {
    begin_stage(sim, 0);
    return;
  }
  // A run restored part way through a stage with its own minimiser goes on with it.
  if (sim.state().protocol_stage < std::int64_t(stages_.size()))
    use_stage_integrator(sim, stages_[std::size_t(sim.state().protocol_stage)]);
  if (sim.step_count() == 0 && sim.state().protocol_stage == 0) {
    const ProtocolStage& first = stages_.front();
    const bool moved =
        first.lambda_x != sim.state().lambda_x || first.lambda_y != sim.state().lambda_y;
    begin_stage(sim, 0);
    // A fresh layer starts in the homogeneous state of the first stage;
    // given positions are kept.
    if (moved && start != Start::kGivenPositions) sim.reset_homogeneous(true);
  }
}

void ProtocolRunner::begin_stage(Simulation& sim, std::int64_t stage) {
  sim.set_protocol_progress(stage, 0);
  sim.set_precise_forces(false);  // each stage starts on the scenario's pass
  if (stage >= std::int64_t(stages_.size())) {
    if (sim.mold()) sim.release_mold();
    sim.set_stage_integrator(std::nullopt);
    return;
  }
  const ProtocolStage& s = stages_[std::size_t(stage)];
  use_stage_integrator(sim, s);
  // Newton converges from close by: its stages start from the previous
  // state carried to the new stretch (the protocols' continuation).
  if (s.lambda_x != sim.state().lambda_x || s.lambda_y != sim.state().lambda_y) {
    if (sim.integrator() == Integrator::kNewton)
      sim.set_stretch_predicted(s.lambda_x, s.lambda_y);
    else
      sim.set_stretch(s.lambda_x, s.lambda_y);
  }
  if (s.perturb) sim.add_perturbation();
  if (s.mold && !sim.mold()) {
    sim.set_mold_depth(0.0);
    sim.press_mold();
  }
  if (!s.mold && sim.mold()) sim.release_mold();
}

void ProtocolRunner::use_stage_integrator(Simulation& sim, const ProtocolStage& s) {
  sim.set_stage_integrator(s.integrator);
}

bool ProtocolRunner::done(const Simulation& sim) const {
  return sim.state().protocol_stage >= std::int64_t(stages_.size());
}

bool ProtocolRunner::after_step(Simulation& sim, double residual) {
  if (done(sim)) return false;
  const std::int64_t stage = sim.state().protocol_stage;
  // A rollback may have returned to an earlier stage.
  while (!points_.empty() && points_.back().stage >= stage) points_.pop_back();
  const std::int64_t steps = sim.state().protocol_stage_steps + 1;
  sim.set_protocol_progress(stage, steps);
  const ProtocolStage& s = stages_[std::size_t(stage)];
  // The mold's ridges go down over the first half of its stage, then hold.
  if (s.mold)
    sim.set_mold_depth(
        std::min(1.0, 2.0 * double(steps) / double(std::max<std::int64_t>(1, s.cap))));
  // One definition of relaxed, the one protocol.csv reports: the largest
  // nodal force of the state now, in double precision. The step's own
  // residual (of the state before it, and single precision with the fast
  // pass) only says when to check; with the fast pass the check (a
  // reference force pass) runs every kConfirmEvery steps of the stage, so
  // its cost stays small and its moments follow from the state alone.
  const bool relaxing = !s.fixed && s.tolerance > 0.0;
  // A tolerance the fast pass's own force error (a few 1e-5 mu a^2, more
  // while sulci collapse) may not resolve hands the stage to the reference
  // pass once that error exceeds a share of it; measured as the stage
  // starts and every kErrorCheckEvery steps. Looser tolerances stay on the
  // fast pass: their relaxation is confirmed in double precision anyway.
  const Scenario& sc = sim.scenario();
  const double force_unit = sc.material.mu * sc.mesh.a * sc.mesh.a;
  if (relaxing && s.tolerance < kFastTolerance * force_unit && sim.steps_use_fast_pass() &&
      (steps - 1) % kErrorCheckEvery == 0 && sim.fast_force_error() > kErrorShare * s.tolerance)
    sim.set_precise_forces(true);
  const bool candidate = relaxing && residual <= s.tolerance && steps >= s.min_steps &&
                         (!sim.steps_use_fast_pass() || steps % kConfirmEvery == 0);
  const bool relaxed = candidate && sim.diagnostics().residual <= s.tolerance;
  if (!relaxed && steps < s.cap) return false;
  ProtocolPoint p;
  p.stage = stage;
  p.phase = s.phase;
  p.state = measure_state(sim);
  p.steps = steps;
  p.relaxed = relaxed;
  points_.push_back(p);
  if (sim.scenario().output.stage_states) ended_state_ = sim.state();
  begin_stage(sim, stage + 1);
  return true;
}

std::string ProtocolRunner::csv_header() {
  return "step,stage,phase,lambda_x,lambda_y,lambda_x_sqrt_lambda_y,energy_ratio,energy,energy_ref,"
         "residual,"
         "contacts,sulci_I,sulci_Y,networks,junctions,steps,relaxed";
}

std::string ProtocolRunner::format_point(const ProtocolPoint& p) {
  const Diagnostics& d = p.state;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%lld,%lld,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%d,%d,%d,%d,%lld,%d",
                static_cast<long long>(d.step), static_cast<long long>(p.stage), p.phase.c_str(),
                d.lambda_x, d.lambda_y, p.measure(), d.energy / d.energy_ref, d.energy,
                d.energy_ref, d.residual, static_cast<long long>(d.contacts), d.sulci.I, d.sulci.Y,
                d.sulci.networks, d.sulci.junctions, static_cast<long long>(p.steps),
                p.relaxed ? 1 : 0);
  return buf;
}

}  // namespace sulci
