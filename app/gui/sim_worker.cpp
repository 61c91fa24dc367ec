#include "app/gui/sim_worker.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/atomic_file.h"
#include "sim/analysis/state_mirror.h"
#include "sim/io/checkpoint.h"

namespace sulci {

SimulationWorker::SimulationWorker(const Scenario& scenario)
    : sim_(std::make_unique<Simulation>(scenario)), driver_(*sim_), scenario_(scenario) {
  // The first snapshot is there before the window draws.
  maker_.make_now(snapshot_job(0.0));
  maker_.start();
  thread_ = std::thread([this] { loop(); });
}

SimulationWorker::~SimulationWorker() {
  exit_ = true;
  if (thread_.joinable()) thread_.join();
}

void SimulationWorker::apply(SimCommand& command) {
  try {
    if (auto* a = std::get_if<ApplyScenario>(&command)) {
      const MeshSpec& m = a->scenario.mesh;
      if (!(m == scenario_.mesh)) {
        // A new mesh starts afresh, at the stretch the layer had.
        Scenario next = a->scenario;
        next.load = at_current_stretch().load;
        sim_ = std::make_unique<Simulation>(next);
        driver_.rebase(*sim_);
        history_restarts_ = true;
        messages_.push_back("restarted on a " + std::to_string(m.nx) + " x " +
                            std::to_string(m.ny) + " x " + std::to_string(m.nz) + " mesh");
      } else {
        sim_->update_parameters(a->scenario);
      }
      scenario_ = a->scenario;
    } else if (auto* st = std::get_if<SetStretch>(&command)) {
      sim_->set_stretch(st->lambda_x, st->lambda_y);
    } else if (auto* mat = std::get_if<SetMaterial>(&command)) {
      sim_->set_material(mat->material);
      scenario_.material = mat->material;
    } else if (auto* dyn = std::get_if<SetDynamics>(&command)) {
      sim_->set_dynamics(dyn->dynamics);
      scenario_.dynamics = dyn->dynamics;
    } else if (auto* r = std::get_if<ResetSimulation>(&command)) {
      if (r->seed >= 0) scenario_.perturbation.seed = r->seed;
      sim_ = std::make_unique<Simulation>(at_current_stretch());
      driver_.rebase(*sim_);
      history_restarts_ = true;
    } else if (auto* s = std::get_if<SaveCheckpoint>(&command)) {
      save_checkpoint(s->path, *sim_);
      messages_.push_back("saved " + s->path);
    } else if (auto* l = std::get_if<LoadCheckpoint>(&command)) {
      Checkpoint c = load_checkpoint(l->path);
      auto loaded = std::make_unique<Simulation>(c.scenario);
      loaded->restore(c.state, &c.last_good);
      sim_ = std::move(loaded);
      driver_.rebase(*sim_);
      scenario_ = c.scenario;
      ++scenario_replaced_;
      history_restarts_ = true;
      messages_.push_back("loaded " + l->path);
    } else if (auto* p = std::get_if<StartProtocol>(&command)) {
      if (!driver_.protocol()) live_dynamics_ = scenario_.dynamics;
      sim_->update_parameters(p->scenario);
      scenario_ = p->scenario;
      driver_.set_protocol(std::make_unique<ProtocolRunner>(*sim_, ProtocolRunner::Start::kNow));
      protocol_kind_ = scenario_.protocol.kind;
      mold_lowering_ = -1;
      paused = false;
      messages_.push_back(mode_name(protocol_kind_) + " started: " +
                          std::to_string(driver_.protocol()->stages().size()) + " stages");
    } else if (std::holds_alternative<StopProtocol>(command)) {
      if (driver_.protocol()) end_protocol("stopped");
    } else if (auto* m = std::get_if<PressMold>(&command)) {
      Scenario next = scenario_;
      next.mold = m->mold;
      sim_->update_parameters(next);
      scenario_ = next;
      sim_->release_mold();
      sim_->set_mold_depth(0.0);
      sim_->press_mold();
      mold_lowering_ = 0;
      messages_.push_back("mold (" + mode_name(m->mold.pattern) +
                          ") pressed: " + std::to_string(sim_->mold()->cells_x()) + " x " +
                          std::to_string(sim_->mold()->cells_y()) + " unit cells");
    } else if (std::holds_alternative<ReleaseMold>(command)) {
      if (sim_->mold()) messages_.push_back("mold released");
      sim_->release_mold();
      mold_lowering_ = -1;
    } else if (auto* j = std::get_if<SaveScenario>(&command)) {
      write_file_atomically(j->path, to_json(at_current_stretch()));
      messages_.push_back("saved " + j->path);
    }
  } catch (const std::exception& e) {
    // Bad input or an unwritable folder: say so and keep running.
    messages_.push_back(std::string("error: ") + e.what());
  }
}

// The worker's parameters, starting from the layer's current stretch.
Scenario SimulationWorker::at_current_stretch() const {
  Scenario s = scenario_;
  s.load = sim_->scenario_at_current_stretch().load;
  return s;
}

void SimulationWorker::end_protocol(const std::string& how) {
  messages_.push_back(mode_name(protocol_kind_) + " " + how);
  last_points_ = driver_.protocol()->points();
  ++protocols_ended_;
  driver_.set_protocol(nullptr);
  // Live stepping stays dynamic: Newton served the protocol only.
  if (scenario_.dynamics.integrator != live_dynamics_.integrator) {
    scenario_.dynamics = live_dynamics_;
    sim_->set_dynamics(live_dynamics_);
  }
}

SnapshotJob SimulationWorker::snapshot_job(double steps_per_second) {
  // Only copies here: the figures are measured on the figure thread.
  SnapshotJob job;
  job.copy = copy_state(*sim_);
  job.clear_history = history_restarts_;
  history_restarts_ = false;
  GuiSnapshot& g = job.head;
  g.scenario = scenario_;
  g.scenario_replaced = scenario_replaced_;
  g.commands_applied = commands_applied_;
  g.steps_per_second = steps_per_second;
  const ProtocolRunner* protocol = driver_.protocol();
  g.protocol_running = protocol != nullptr;
  g.protocol_kind = protocol_kind_;
  g.protocol_points = protocol ? protocol->points() : last_points_;
  g.protocol_stage = sim_->state().protocol_stage;
  g.protocol_stages = protocol ? std::int64_t(protocol->stages().size()) : 0;
  g.newton_running = protocol && scenario_.dynamics.integrator == Integrator::kNewton;
  g.newton = sim_->last_newton();
  g.newton_iterations = sim_->state().protocol_stage_steps;
  g.mold_pressed = sim_->mold() != nullptr;
  g.protocols_ended = protocols_ended_;
  g.messages = std::move(messages_);
  messages_.clear();
  return job;
}

void SimulationWorker::loop() {
  using clock = std::chrono::steady_clock;
  auto last_publish = clock::now();
  std::int64_t steps_since = 0;
  bool dirty = false;
  int threads_in_use = 0;
  while (!exit_) {
    if (threads_ > 0 && threads_ != threads_in_use) {
      threads_in_use = threads_;
      omp_set_num_threads(threads_in_use);
    }
    for (SimCommand& c : commands_.drain()) {
      apply(c);
      ++commands_applied_;
      dirty = true;
    }
    const bool stepping = !paused || single_steps > 0;
    if (stepping) {
      // The window's own mold lowering, while no protocol drives the mold.
      const bool lowering = mold_lowering_ >= 0 && !driver_.protocol();
      const StepEvents e = driver_.step();
      if (e.stopped) {
        messages_.push_back("paused: " + e.stop_message);
        paused = true;
      } else {
        if (lowering) {
          sim_->set_mold_depth(double(++mold_lowering_) / kMoldLoweringSteps);
          if (mold_lowering_ >= kMoldLoweringSteps) mold_lowering_ = -1;
        }
        if (e.stage_ended) {
          const ProtocolPoint& p = *e.stage_ended;
          char text[200];
          std::snprintf(text, sizeof text,
                        "%s: lambda_x %.4f %s after %lld steps, U/U_ref %.5f, %d I, %d Y",
                        p.phase.c_str(), p.state.lambda_x, p.relaxed ? "relaxed" : "capped",
                        static_cast<long long>(p.steps), p.state.energy / p.state.energy_ref,
                        p.state.sulci.I, p.state.sulci.Y);
          messages_.push_back(text);
        }
        if (e.finished) end_protocol("finished");
      }
      if (single_steps > 0) --single_steps;
      ++steps_since;
      dirty = true;
      for (const FaultEvent& f : e.faults) {
        char text[320];
        std::snprintf(text, sizeof text,
                      "step %lld: %s; rolled back to step %lld with the time step cut to %.3g "
                      "of its setting",
                      static_cast<long long>(f.step), f.reason.c_str(),
                      static_cast<long long>(f.rolled_back_to), f.new_dt_scale);
        messages_.push_back(text);
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    // A snapshot's copy is cheap, its figures (off this thread) are not: ~8 a second.
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_publish).count();
    if (dirty && (since > 0.12 || !stepping || !messages_.empty())) {
      maker_.submit(snapshot_job(since > 0 ? double(steps_since) / since : 0.0));
      last_publish = now;
      steps_since = 0;
      dirty = false;
    }
  }
}

}  // namespace sulci
