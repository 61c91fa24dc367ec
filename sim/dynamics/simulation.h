#pragma once
/// @file simulation.h
/// The simulated layer: mesh, material, growth and the damped Newtonian
/// dynamics of the supplement. One thread owns a Simulation; it is stepped,
/// queried and changed between steps.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/contact/contact_model.h"
#include "sim/contact/mold_stamp.h"
#include "sim/dynamics/diagnostics.h"
#include "sim/dynamics/newton_minimizer.h"
#include "sim/elastic/cube_kernel.h"
#include "sim/elastic/elastic_forces.h"
#include "sim/mesh/tet_mesh.h"
#include "sim/scenario/physical_units.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// A numerical fault the simulation recovered from (or gave up on).
struct FaultEvent {
  std::int64_t step = 0;  ///< step at which the fault was detected
  std::int64_t rolled_back_to = 0;
  std::string reason;  ///< "non-finite forces" or "N inverted elements"
  double new_dt_scale = 1.0;
};

/// Thrown by advance() after repeated faults: the run cannot go on.
class SimulationFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The part of the state that evolves: what a checkpoint stores besides the scenario.
struct DynamicState {
  std::int64_t step = 0;
  double time = 0.0;
  double lambda_x = 1.0, lambda_y = 1.0;
  double dt_scale = 1.0;        ///< < 1 after numerical faults halved the time step
  std::int64_t recoveries = 0;  ///< faults recovered from by rollback so far
  // FIRE's own state (dynamics.integrator = Integrator::kFire): its time step in units
  // of dt(), the mixing factor, and the steps since the power was last negative.
  double fire_dt_ratio = 1.0;
  double fire_alpha = 0.25;
  std::int64_t fire_positive_steps = 0;
  // Where a protocol (sim/protocol/protocol_runner.h) stands: its stage and the steps
  // taken in it, and whether the mold is pressed.
  std::int64_t protocol_stage = 0;
  std::int64_t protocol_stage_steps = 0;
  bool mold_pressed = false;
  double mold_depth = 1.0;  ///< fraction of mold.depth the ridges are lowered to
  /// The stage's tolerance lies below the fast pass's force error: its steps
  /// use the reference pass (set by the protocol, cleared at each stage).
  bool precise_forces = false;
  std::vector<double> x, v;  ///< positions and velocities, xyz interleaved
};

class Simulation {
 public:
  /// Builds the mesh, the homogeneous compressed state and the seeded
  /// perturbation. Throws ScenarioError for an invalid scenario or one whose
  /// memory estimate exceeds the machine's memory.
  explicit Simulation(const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const Scenario& scenario() const { return scenario_; }
  /// The scenario with its load at the state's stretch: where a new run
  /// made from this state starts.
  Scenario scenario_at_current_stretch() const {
    Scenario s = scenario_;
    s.load.lambda_x = state_.lambda_x;
    s.load.lambda_y = state_.lambda_y;
    return s;
  }
  const TetMesh& mesh() const { return mesh_; }

  /// Advance n steps. Returns the residual (largest nodal force on a free
  /// node) of the last state whose forces were computed.
  ///
  /// After every step the forces are checked: non-finite values or inverted
  /// elements roll the state back to the last good one (kept every
  /// kGoodStateEvery steps), halve the time step and return at once (fewer
  /// than n steps on); each such event is kept in faults(). Below 1/64 of the scenario's time step
  /// it throws SimulationFault, leaving the last good state in place.
  double advance(std::int64_t n = 1);

  static constexpr std::int64_t kGoodStateEvery = 100;
  static constexpr double kSmallestDtScale = 1.0 / 64.0;

  /// Faults recovered from since construction or restore, oldest first.
  const std::vector<FaultEvent>& faults() const { return faults_; }

  /// Forces on every node (xyz interleaved) in the current state, without
  /// stepping; base nodes carry their reaction forces.
  const std::vector<double>& evaluate_forces();

  /// Energy, kinetic energy, residual and inverted count of the current
  /// state (the sulcus counts are measure_state()'s, sim/analysis).
  Diagnostics diagnostics();

  /// Take every parameter but the mesh and the stretch from a scenario with
  /// the same mesh, keeping the state (positions, velocities, step and the
  /// stretch, which the state owns: the scenario's load is only where a run
  /// starts). Throws ScenarioError if it is invalid or its mesh differs.
  void update_parameters(const Scenario& scenario);

  /// New material constants: re-derives the time step, the contact and
  /// mold stiffnesses and the fast kernel's constants, nothing else.
  /// Throws ScenarioError if they are out of range.
  void set_material(const MaterialSpec& material);

  /// New dynamics settings (integrator, kernel, time-step factor, damping).
  /// Throws ScenarioError if they are out of range.
  void set_dynamics(const DynamicsSpec& dynamics);

  /// Change the imposed stretches (through the growth G); positions are
  /// kept. Throws ScenarioError unless both are finite and in (0, 4].
  void set_stretch(double lambda_x, double lambda_y);

  /// Change the stretches and predict the layer's shape at them from the
  /// current one: every height scaled by the ratio of the homogeneous
  /// states' vertical stretches, exact for a homogeneous layer (the
  /// periodic box is fixed, so only the thickness changes). The Newton
  /// minimizer's protocol stages start from this prediction.
  void set_stretch_predicted(double lambda_x, double lambda_y);

  /// Put the layer in the homogeneous state at the current stretches,
  /// at rest, with the scenario's seeded perturbation (or none).
  void reset_homogeneous(bool perturb);

  /// Add the scenario's seeded random vertical displacements to the surface.
  void add_perturbation();

  double dt() const { return units_.time_step * state_.dt_scale; }
  double node_mass() const { return units_.node_mass; }
  std::int64_t step_count() const { return state_.step; }
  const DynamicState& state() const { return state_; }

  /// Replace the evolving state (from a checkpoint); sizes must match the
  /// mesh. `last_good`, when given with positions, becomes the rollback
  /// target (so a resumed run rolls back where the uninterrupted one would);
  /// otherwise the state itself is.
  void restore(const DynamicState& state, const DynamicState* last_good = nullptr);
  /// restore() a later state of the same run (a mirror's next copy) without
  /// dropping the contact lists: the next force evaluation checks every node
  /// against the positions the lists were made at and searches again for
  /// those that moved past the skin, as after a step (all of them after a
  /// large jump), so any positions give the same pairs.
  void follow(const DynamicState& state);

  /// The state a fault rolls back to (empty before the first step).
  const DynamicState& last_good() const { return last_good_; }

  /// U_ref at the current stretches: W_hom times the grown reference volume.
  double reference_energy() const;

  /// Per surface node (n - first_surface_node), 1 where it was in
  /// self-contact at the last force evaluation; all 0 with contact off.
  const std::vector<std::uint8_t>& contact_flags() const;

  /// The reference shapes grown by the current G, and the material.
  const GrownShapes& grown_shapes() const { return shapes_; }
  const NeoHookean& material() const { return params_.material; }

  /// Record where a protocol stands (kept in the state and checkpoints).
  void set_protocol_progress(std::int64_t stage, std::int64_t steps_in_stage) {
    state_.protocol_stage = stage;
    state_.protocol_stage_steps = steps_in_stage;
  }

  /// Press the scenario's mold (mold.*) onto the layer, its flat underside
  /// at the homogeneous state's top at the current stretch; throws
  /// ScenarioError when mold.pattern is "none" or cannot fit the box.
  void press_mold();
  /// The same with the flat underside at `top` (a copy of another
  /// simulation's pressed mold, which may have been pressed at another stretch).
  void press_mold_at(double top);
  /// Lower the pressed mold's ridges to this fraction (0 to 1) of mold.depth.
  void set_mold_depth(double fraction);
  /// Lift the mold off; the layer keeps its shape and relaxes from there.
  void release_mold();
  /// The pressed stamp, or null.
  const MoldStamp* mold() const { return mold_.get(); }

  /// Whether the steps use the fast cube kernel (dynamics.kernel "fast",
  /// or "auto" on a rect mesh without viscosity).
  bool uses_fast_kernel() const { return fast_ != nullptr; }
  /// Whether the steps now use the fast pass (it applies, and the state
  /// does not ask for the reference one).
  bool steps_use_fast_pass() const {
    return fast_ && !state_.precise_forces && integrator() != Integrator::kNewton;
  }
  /// The minimiser the steps use: a protocol stage's own (set_stage_integrator),
  /// else dynamics.integrator.
  Integrator integrator() const {
    return stage_integrator_.value_or(scenario_.dynamics.integrator);
  }
  /// A protocol stage's own minimiser (nothing: dynamics.integrator). The
  /// scenario, and so a checkpoint's, keeps its own; the protocol sets it again
  /// on resume from the stage it is in.
  void set_stage_integrator(std::optional<Integrator> integrator) {
    stage_integrator_ = integrator;
  }
  /// The account of the last Newton iteration (dynamics.integrator "newton").
  const NewtonReport& last_newton() const { return last_newton_; }
  /// Steps with the reference pass (on) or the scenario's choice (off).
  void set_precise_forces(bool on) { state_.precise_forces = on; }
  /// The largest difference, over the free nodes, between the fast pass's
  /// and the reference pass's elastic (and viscous) force on a node now
  /// (0 without the fast pass). Serial in node order: the same bits on any
  /// thread count.
  double fast_force_error();
  /// The contact model, or null when contact is disabled.
  const ContactModel* contact() const { return contact_.get(); }

 private:
  /// Forces at the current state; `for_step` lets the fast kernel serve
  /// (energies, diagnostics and checks keep the reference pass).
  void compute_forces(ElasticTally* tally, ContactTally* contact_tally, bool for_step = false);
  /// Material, time step, damping and contact from scenario_.
  void apply_parameters();
  /// Take `next` (same mesh) as the scenario: validated, then re-derived.
  void take_scenario(const Scenario& next);
  double integrate();
  /// FIRE 2.0 (Guenole et al. 2020) with semi-implicit Euler steps.
  double integrate_fire();
  /// One Newton iteration (sim/dynamics/newton_minimizer.h); the nodes end at rest.
  double integrate_newton();
  /// Set each free velocity component to new_velocity(v, f), move the nodes
  /// by v dt, advance the clock; returns the residual of f.
  template <class VelocityUpdate>
  double move_nodes(double dt, VelocityUpdate&& new_velocity);
  /// Press or lift the mold to match state_.mold_pressed.
  void sync_mold();
  /// Roll back to the last good state and halve the time step.
  void recover(const std::string& reason);

  Scenario scenario_;
  TetMesh mesh_;
  GrownShapes shapes_;
  ElasticParams params_;
  PhysicalUnits units_;  ///< scenario_ in the simulation's units
  DynamicState state_;
  std::vector<double> force_;
  std::vector<double> batch_energy_;
  std::unique_ptr<ContactModel> contact_;    ///< refers to mesh_
  std::unique_ptr<MoldStamp> mold_;          ///< refers to mesh_
  std::unique_ptr<NewtonMinimizer> newton_;  ///< made at its first iteration; refers to mesh_
  NewtonReport last_newton_;
  std::optional<Integrator> stage_integrator_;
  std::unique_ptr<CubeKernel> fast_;  ///< dynamics.kernel = ForceKernel::kFast; refers to mesh_
  double mold_energy_ = 0.0;
  std::vector<std::uint8_t> no_contact_;
  DynamicState last_good_;
  std::vector<FaultEvent> faults_;
  std::int64_t last_inverted_ = 0;
};

}  // namespace sulci
