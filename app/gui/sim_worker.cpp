#include "app/gui/sim_worker.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/atomic_file.h"
#include "sim/checkpoint.h"

namespace sulci {

SimulationWorker::SimulationWorker(const Scenario& scenario)
    : sim_(std::make_unique<Simulation>(scenario)), scenario_(scenario) {
  publish(0.0);
  thread_ = std::thread([this] { loop(); });
}

SimulationWorker::~SimulationWorker() {
  exit_ = true;
  if (thread_.joinable()) thread_.join();
}

void SimulationWorker::apply(SimCommand& command) {
  try {
    if (auto* a = std::get_if<ApplyScenario>(&command)) {
      const MeshSpec &m = a->scenario.mesh, &o = scenario_.mesh;
      if (m.nx != o.nx || m.ny != o.ny || m.nz != o.nz || m.a != o.a || m.kind != o.kind) {
        sim_ = std::make_unique<Simulation>(a->scenario);  // a new mesh starts afresh
        history_.clear();
        messages_.push_back("restarted on a " + std::to_string(m.nx) + " x " + std::to_string(m.ny) + " x " +
                            std::to_string(m.nz) + " mesh");
      } else {
        sim_->update_parameters(a->scenario);
      }
      scenario_ = a->scenario;
    } else if (auto* r = std::get_if<ResetSimulation>(&command)) {
      if (r->seed >= 0) scenario_.perturbation.seed = r->seed;
      sim_ = std::make_unique<Simulation>(scenario_);
      history_.clear();
    } else if (auto* s = std::get_if<SaveCheckpoint>(&command)) {
      save_checkpoint(s->path, *sim_);
      messages_.push_back("saved " + s->path);
    } else if (auto* l = std::get_if<LoadCheckpoint>(&command)) {
      Checkpoint c = load_checkpoint(l->path);
      auto loaded = std::make_unique<Simulation>(c.scenario);
      loaded->restore(c.state);
      sim_ = std::move(loaded);
      scenario_ = c.scenario;
      scenario_.load.lambda_x = c.state.lambda_x;
      scenario_.load.lambda_y = c.state.lambda_y;
      history_.clear();
      messages_.push_back("loaded " + l->path);
    } else if (auto* ramp = std::get_if<StartRamp>(&command)) {
      ramp_ = std::make_unique<RampProtocol>(ramp->spec, *sim_);
      paused = false;
      messages_.push_back("ramp to lambda_x = " + std::to_string(ramp->spec.target_lambda_x) + " started");
    } else if (std::holds_alternative<StopRamp>(command)) {
      if (ramp_) messages_.push_back("ramp stopped");
      ramp_.reset();
    } else if (auto* j = std::get_if<SaveScenario>(&command)) {
      write_file_atomically(j->path, to_json(scenario_));
      messages_.push_back("saved " + j->path);
    }
  } catch (const std::exception& e) {
    // Bad input or an unwritable folder: say so and keep running.
    messages_.push_back(std::string("error: ") + e.what());
  }
}

void SimulationWorker::publish(double steps_per_second) {
  GuiSnapshot& g = snapshots_.back();
  g.diagnostics = sim_->diagnostics();
  g.surface = make_surface_snapshot(*sim_, g.diagnostics);
  g.scenario = scenario_;
  g.steps_per_second = steps_per_second;
  const Diagnostics& d = g.diagnostics;
  if (history_.empty() || history_.back().time != d.time)
    history_.push_back({d.time, std::sqrt(d.lambda_x * d.lambda_y), d.energy / d.energy_ref});
  if (history_.size() > 4000) history_.erase(history_.begin(), history_.begin() + 2000);
  g.history = history_;
  g.ramp_running = ramp_ != nullptr;
  g.ramp_points = ramp_ ? ramp_->points() : last_ramp_;
  g.messages = std::move(messages_);
  messages_.clear();
  g.serial = ++serial_;
  snapshots_.publish();
}

void SimulationWorker::loop() {
  using clock = std::chrono::steady_clock;
  std::size_t faults_seen = 0;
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
      faults_seen = 0;
      dirty = true;
    }
    const bool stepping = !paused || single_steps > 0;
    if (stepping) {
      try {
        const double residual = sim_->advance(1);
        if (ramp_ && ramp_->after_step(*sim_, residual)) {
          const RampPoint& p = ramp_->points().back();
          scenario_.load.lambda_x = sim_->state().lambda_x;
          scenario_.load.lambda_y = sim_->state().lambda_y;
          char text[160];
          std::snprintf(text, sizeof text, "ramp: lambda_x %.4f %s after %lld steps, U/U_ref %.5f, %lld contacts",
                        p.lambda_x, p.relaxed ? "relaxed" : "capped", static_cast<long long>(p.steps),
                        p.energy_ratio, static_cast<long long>(p.contacts));
          messages_.push_back(text);
        }
        if (ramp_ && ramp_->done()) {
          messages_.push_back("ramp finished");
          last_ramp_ = ramp_->points();
          ramp_.reset();
        }
      } catch (const SimulationFault& e) {
        messages_.push_back(std::string("paused: ") + e.what());
        paused = true;
      }
      if (single_steps > 0) --single_steps;
      ++steps_since;
      dirty = true;
      for (; faults_seen < sim_->faults().size(); ++faults_seen) {
        const FaultEvent& f = sim_->faults()[faults_seen];
        messages_.push_back("step " + std::to_string(f.step) + ": " + f.reason + "; rolled back, dt x " +
                            std::to_string(f.new_dt_scale));
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    // A snapshot costs about one force evaluation: at most ~8 a second.
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_publish).count();
    if (dirty && (since > 0.12 || !stepping || !messages_.empty())) {
      publish(since > 0 ? double(steps_since) / since : 0.0);
      last_publish = now;
      steps_since = 0;
      dirty = false;
    }
  }
}

}  // namespace sulci
