#include "sim/dynamics/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/homogeneous_state.h"
#include "sim/core/random.h"
#include "sim/mesh/layer_mesh.h"
#include "sim/scenario/physical_units.h"

namespace sulci {

Simulation::Simulation(const Scenario& scenario) : scenario_(scenario) {
  validate(scenario_);
  check_memory_fits(scenario_, available_memory_bytes());
  try {
    mesh_ = build_layer_mesh(scenario_.mesh);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  force_.assign(3 * std::size_t(mesh_.num_nodes()), 0.0);
  apply_parameters();
  no_contact_.assign(std::size_t(mesh_.nx) * mesh_.ny, 0);
  state_.lambda_x = scenario_.load.lambda_x;
  state_.lambda_y = scenario_.load.lambda_y;
  set_stretch(state_.lambda_x, state_.lambda_y);
  reset_homogeneous(true);
}

Simulation::~Simulation() = default;

void Simulation::apply_parameters() {
  units_ = physical_units(scenario_);
  params_.material = {scenario_.material.mu, scenario_.material.K};
  params_.eta = scenario_.material.eta;
  // Both lattices have their fast pass: "auto" is "fast".
  if (scenario_.dynamics.kernel != ForceKernel::kReference) {
    if (!fast_) fast_ = std::make_unique<CubeKernel>(mesh_);
    if (!shapes_.dm_inv.empty()) fast_->set_shapes(shapes_, params_.material, params_.eta);
  } else {
    fast_.reset();
  }
  if (scenario_.contact.enabled) {
    // The supplement's penalty: stiffness K a^3 (its K a^2 at a = 1), range a/3 by default.
    const ContactParams cp{units_.contact_stiffness, units_.contact_range, units_.contact_skin,
                           units_.contact_near_skin};
    if (contact_)
      contact_->set_params(cp);
    else
      contact_ = std::make_unique<ContactModel>(mesh_, cp);
  } else {
    contact_.reset();
  }
  // A pressed stamp takes the new stiffness at once.
  if (mold_) press_mold();
}

void Simulation::take_scenario(const Scenario& next) {
  validate(next);
  if (!(next.mesh == scenario_.mesh))
    throw ScenarioError("the mesh cannot change without a restart");
  scenario_ = next;
  apply_parameters();
}

void Simulation::update_parameters(const Scenario& scenario) {
  take_scenario(scenario);
}

void Simulation::set_material(const MaterialSpec& material) {
  Scenario next = scenario_;
  next.material = material;
  take_scenario(next);
}

void Simulation::set_dynamics(const DynamicsSpec& dynamics) {
  Scenario next = scenario_;
  next.dynamics = dynamics;
  take_scenario(next);
}

const std::vector<std::uint8_t>& Simulation::contact_flags() const {
  return contact_ ? contact_->in_contact() : no_contact_;
}

void Simulation::set_stretch(double lambda_x, double lambda_y) {
  for (const double l : {lambda_x, lambda_y})
    if (!(l > 0.0 && l <= 4.0))
      throw ScenarioError("lambda = " + std::to_string(l) +
                          " is invalid: allowed: a number in (0, 4]");
  state_.lambda_x = lambda_x;
  state_.lambda_y = lambda_y;
  shapes_ = grow_shapes(mesh_, Eigen::Vector3d(1.0 / lambda_x, 1.0 / lambda_y, 1.0));
  if (fast_) fast_->set_shapes(shapes_, params_.material, params_.eta);
}

void Simulation::set_stretch_predicted(double lambda_x, double lambda_y) {
  const double before = vertical_stretch(params_.material, state_.lambda_x, state_.lambda_y);
  set_stretch(lambda_x, lambda_y);
  const double ratio = vertical_stretch(params_.material, lambda_x, lambda_y) / before;
  for (std::size_t n = 2; n < state_.x.size(); n += 3) state_.x[n] *= ratio;
  if (contact_) contact_->invalidate();
}

void Simulation::reset_homogeneous(bool perturb) {
  const double lz = vertical_stretch(params_.material, state_.lambda_x, state_.lambda_y);
  state_.x = mesh_.rest;
  for (std::size_t n = 0; n < state_.x.size() / 3; ++n) state_.x[3 * n + 2] *= lz;
  state_.v.assign(state_.x.size(), 0.0);
  if (perturb) add_perturbation();
}

void Simulation::add_perturbation() {
  if (!(scenario_.perturbation.amplitude > 0.0)) return;
  // Surface nodes in index order, so the same seed gives the same field.
  SplitMix64 rng(std::uint64_t(scenario_.perturbation.seed));
  const double amp = units_.perturbation;
  for (int n = mesh_.first_surface_node(); n < mesh_.num_nodes(); ++n)
    state_.x[3 * std::size_t(n) + 2] += amp * rng.symmetric();
  if (contact_) contact_->invalidate();
}

double Simulation::reference_energy() const {
  const double volume = mesh_.volume / (state_.lambda_x * state_.lambda_y);
  return homogeneous_energy_density(params_.material, state_.lambda_x, state_.lambda_y) * volume;
}

void Simulation::compute_forces(ElasticTally* tally, ContactTally* contact_tally, bool for_step) {
  if (for_step && steps_use_fast_pass() && !tally) {
    // Every node is reached: no clearing.
    last_inverted_ = fast_->set_forces(state_.x.data(), force_.data(), state_.v.data());
  } else {
    std::fill(force_.begin(), force_.end(), 0.0);
    last_inverted_ = add_elastic_forces(mesh_, shapes_, params_, state_.x.data(), state_.v.data(),
                                        force_.data(), tally, &batch_energy_);
  }
  if (contact_) contact_->add_forces(state_.x.data(), force_.data(), contact_tally);
  mold_energy_ = mold_ ? mold_->add_forces(state_.x.data(), force_.data()) : 0.0;
}

void Simulation::press_mold() {
  const double lz = vertical_stretch(params_.material, state_.lambda_x, state_.lambda_y);
  press_mold_at((mesh_.nz - 1) * mesh_.a * lz);
}

void Simulation::press_mold_at(double top) {
  try {
    mold_ = std::make_unique<MoldStamp>(mold_geometry(scenario_), mesh_, top);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  mold_->set_pressed(state_.mold_depth);
  state_.mold_pressed = true;
}

void Simulation::set_mold_depth(double fraction) {
  state_.mold_depth = std::clamp(fraction, 0.0, 1.0);
  if (mold_) mold_->set_pressed(state_.mold_depth);
}

void Simulation::release_mold() {
  mold_.reset();
  state_.mold_pressed = false;
}

double Simulation::fast_force_error() {
  if (!fast_) return 0.0;
  std::vector<double> reference(force_.size(), 0.0), fast(force_.size(), 0.0);
  add_elastic_forces(mesh_, shapes_, params_, state_.x.data(), state_.v.data(), reference.data(),
                     nullptr, &batch_energy_);
  fast_->set_forces(state_.x.data(), fast.data(), state_.v.data());
  double worst2 = 0.0;
  for (std::size_t n = 3 * std::size_t(mesh_.first_free_node()); n < fast.size(); n += 3) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k)
      d2 += (fast[n + k] - reference[n + k]) * (fast[n + k] - reference[n + k]);
    worst2 = std::max(worst2, d2);
  }
  return std::sqrt(worst2);
}

const std::vector<double>& Simulation::evaluate_forces() {
  compute_forces(nullptr, nullptr);
  return force_;
}

namespace {

// Sums of f.v, f.f and v.v over [begin, end) in fixed blocks, added in block
// order: the same bits with any thread count.
struct PowerSums {
  double fv = 0, ff = 0, vv = 0;
};
PowerSums power_sums(const double* f, const double* v, std::int64_t begin, std::int64_t end) {
  constexpr std::int64_t kBlock = 8192;
  const std::int64_t blocks = (end - begin + kBlock - 1) / kBlock;
  std::vector<PowerSums> partial(std::size_t(std::max<std::int64_t>(blocks, 0)));
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    PowerSums p;
    for (std::int64_t i = begin + b * kBlock; i < std::min(end, begin + (b + 1) * kBlock); ++i) {
      p.fv += f[i] * v[i];
      p.ff += f[i] * f[i];
      p.vv += v[i] * v[i];
    }
    partial[b] = p;
  }
  PowerSums total;
  for (const PowerSums& p : partial) {
    total.fv += p.fv;
    total.ff += p.ff;
    total.vv += p.vv;
  }
  return total;
}

// FIRE 2.0 parameters (Guenole et al. 2020, Table 1), dt bounds in units of dt().
constexpr std::int64_t kFireDelay = 20;
constexpr double kFireGrow = 1.1, kFireShrink = 0.5, kFireAlpha0 = 0.25, kFireAlphaShrink = 0.99;
constexpr double kFireMaxRatio = 3.0, kFireMinRatio = 0.02;

}  // namespace

double Simulation::integrate_fire() {
  const std::int64_t begin = 3 * std::int64_t(mesh_.first_free_node());
  const std::int64_t end = std::int64_t(state_.x.size());
  double* x = state_.x.data();
  double* v = state_.v.data();
  const double* f = force_.data();
  DynamicState& s = state_;
  const PowerSums before = power_sums(f, v, begin, end);
  double dt = s.fire_dt_ratio * this->dt();
  PowerSums now = before;
  if (before.fv > 0.0) {
    if (++s.fire_positive_steps > kFireDelay) {
      s.fire_dt_ratio = std::min(s.fire_dt_ratio * kFireGrow, kFireMaxRatio);
      s.fire_alpha *= kFireAlphaShrink;
    }
  } else {
    // Going uphill: step back half a step, stop, and start again carefully.
    s.fire_positive_steps = 0;
    s.fire_dt_ratio = std::max(s.fire_dt_ratio * kFireShrink, kFireMinRatio);
    s.fire_alpha = kFireAlpha0;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = begin; i < end; ++i) {
      x[i] -= 0.5 * dt * v[i];
      v[i] = 0.0;
    }
    dt = s.fire_dt_ratio * this->dt();
    now.fv = now.vv = 0.0;
  }
  // Semi-implicit Euler, then mix the velocity towards the force direction,
  // in one pass: the kicked velocity v + c f has |v + c f|^2 = vv + 2 c fv +
  // c^2 ff, so its mixing weight needs no pass of its own.
  const double c = dt / units_.node_mass;
  const double kicked2 = std::max(0.0, now.vv + 2.0 * c * now.fv + c * c * now.ff);
  const double mix = now.ff > 0.0 ? s.fire_alpha * std::sqrt(kicked2 / now.ff) : 0.0;
  const double keep = 1.0 - s.fire_alpha;
  return move_nodes(dt, [&](double vi, double fi) { return keep * (vi + fi * c) + mix * fi; });
}

double Simulation::integrate_newton() {
  if (!newton_) newton_ = std::make_unique<NewtonMinimizer>(mesh_);
  const EnergyTerms terms{&mesh_, &shapes_, params_.material, contact_.get(), mold_.get()};
  last_newton_ = newton_->iterate(terms, state_.x);
  // A static minimizer: no velocities, no clock.
  std::fill(state_.v.begin(), state_.v.end(), 0.0);
  state_.step += 1;
  last_inverted_ = 0;
  return last_newton_.residual;
}

double Simulation::integrate() {
  if (integrator() == Integrator::kFire) return integrate_fire();
  // v(t+dt) = v + (f - gamma v)/m dt;  x(t+dt) = x + v(t+dt) dt  (supplement).
  const double dt = this->dt(), c = dt / units_.node_mass;
  return move_nodes(dt, [&](double vi, double fi) { return vi + (fi - units_.damping * vi) * c; });
}

template <class VelocityUpdate>
double Simulation::move_nodes(double dt, VelocityUpdate&& new_velocity) {
  const std::int64_t begin = 3 * std::int64_t(mesh_.first_free_node());
  const std::int64_t end = std::int64_t(state_.x.size());
  double* x = state_.x.data();
  double* v = state_.v.data();
  const double* f = force_.data();
  double residual2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : residual2)
  for (std::int64_t n = begin; n < end; n += 3) {
    double f2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      v[n + d] = new_velocity(v[n + d], f[n + d]);
      x[n + d] += v[n + d] * dt;
      f2 += f[n + d] * f[n + d];
    }
    residual2 = std::max(residual2, f2);
  }
  state_.step += 1;
  state_.time += dt;
  return std::sqrt(residual2);
}

double Simulation::advance(std::int64_t n) {
  double residual = 0.0;
  const std::int64_t target = state_.step + n;
  while (state_.step < target) {
    if (state_.step % kGoodStateEvery == 0 || last_good_.x.empty()) last_good_ = state_;
    if (integrator() == Integrator::kNewton) {
      residual = integrate_newton();
    } else {
      compute_forces(nullptr, nullptr, true);
      residual = integrate();
    }
    // integrate() reports the residual of the forces it used: a fault in them
    // means the step just taken is bad too.
    // After a rollback return at once: the caller sees the step count go
    // back and can redo whatever it did since (a protocol's stage, rows).
    if (!std::isfinite(residual)) {
      recover("non-finite forces");
      break;
    }
    if (last_inverted_ > 0) {
      recover(std::to_string(last_inverted_) + " inverted elements");
      break;
    }
  }
  return residual;
}

void Simulation::recover(const std::string& reason) {
  FaultEvent e;
  e.step = state_.step;
  e.rolled_back_to = last_good_.step;
  e.reason = reason;
  e.new_dt_scale = 0.5 * last_good_.dt_scale;
  if (e.new_dt_scale < kSmallestDtScale) {
    // Give up on the last good state, not on the faulty one.
    state_ = last_good_;
    set_stretch(state_.lambda_x, state_.lambda_y);
    sync_mold();
    if (contact_) contact_->invalidate();
    throw SimulationFault("step " + std::to_string(e.step) + ": " + reason +
                          " even with the time step cut to 1/" +
                          std::to_string(int(1.0 / last_good_.dt_scale)) +
                          " of dynamics.dt_factor; the last good state (step " +
                          std::to_string(last_good_.step) + ") is kept");
  }
  const std::int64_t recoveries = state_.recoveries + 1;
  state_ = last_good_;
  state_.dt_scale = e.new_dt_scale;
  state_.recoveries = recoveries;
  last_good_ = state_;
  faults_.push_back(e);
  // The good state may predate a protocol's change of stretch or mold.
  set_stretch(state_.lambda_x, state_.lambda_y);
  sync_mold();
  if (contact_) contact_->invalidate();
}

void Simulation::sync_mold() {
  if (state_.mold_pressed && !mold_) press_mold();
  if (!state_.mold_pressed && mold_) release_mold();
  if (mold_) mold_->set_pressed(state_.mold_depth);
}

Diagnostics Simulation::diagnostics() {
  ElasticTally tally;
  ContactTally contact;
  compute_forces(&tally, &contact);
  Diagnostics d;
  d.step = state_.step;
  d.time = state_.time;
  d.lambda_x = state_.lambda_x;
  d.lambda_y = state_.lambda_y;
  d.energy = tally.energy;
  d.inverted = tally.inverted;
  d.energy_ref = reference_energy();
  d.contact_energy = contact.energy;
  d.contacts = contact.contacts;
  d.dt = dt();
  d.recoveries = state_.recoveries;
  d.mold_energy = mold_energy_;
  // Serial sums in node order: the same bits with any thread count.
  double v2 = 0.0, r2 = 0.0;
  for (std::size_t n = 3 * std::size_t(mesh_.first_free_node()); n < state_.x.size(); n += 3) {
    double f2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      v2 += state_.v[n + k] * state_.v[n + k];
      f2 += force_[n + k] * force_[n + k];
    }
    r2 = std::max(r2, f2);
  }
  d.kinetic = 0.5 * units_.node_mass * v2;
  d.residual = std::sqrt(r2);
  return d;
}

void Simulation::restore(const DynamicState& state, const DynamicState* last_good) {
  for (const DynamicState* s : {&state, last_good})
    if (s && !(s == last_good && s->x.empty()) &&
        (s->x.size() != state_.x.size() || s->v.size() != state_.v.size()))
      throw ScenarioError("state has " + std::to_string(s->x.size() / 3) +
                          " nodes but the mesh has " + std::to_string(state_.x.size() / 3));
  set_stretch(state.lambda_x, state.lambda_y);
  state_ = state;
  last_good_ = last_good && !last_good->x.empty() ? *last_good : state_;
  faults_.clear();
  sync_mold();
  if (contact_) contact_->invalidate();
}

void Simulation::follow(const DynamicState& state) {
  if (state.x.size() != state_.x.size() || state.v.size() != state_.v.size())
    throw ScenarioError("state has " + std::to_string(state.x.size() / 3) +
                        " nodes but the mesh has " + std::to_string(state_.x.size() / 3));
  set_stretch(state.lambda_x, state.lambda_y);
  state_ = state;
  last_good_ = state_;
  faults_.clear();
  sync_mold();
}

}  // namespace sulci
