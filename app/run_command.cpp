#include "app/run_command.h"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <cstdio>
#include <filesystem>

#include "app/output_folder.h"
#include "app/progress_bar.h"
#include "sim/atomic_file.h"
#include "sim/checkpoint.h"
#include "sim/energy_log.h"
#include "sim/simulation.h"
#include "sim/surface_snapshot.h"

namespace sulci {

namespace {

std::atomic<int> g_signal{0};
void on_signal(int sig) { g_signal.store(sig); }

std::string status_text(const Diagnostics& d) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "U/Uref=%.6f residual=%.3g", d.energy / d.energy_ref, d.residual);
  return buf;
}

}  // namespace

int run_command(const RunOptions& o) {
  Scenario scenario;
  try {
    scenario = load_scenario_file(o.scenario_path);
    for (const auto& a : o.overrides) apply_override(scenario, a);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    return 2;
  }
  if (o.threads < 0 || o.threads > 1024) {
    std::fprintf(stderr, "sulci run: --threads = %d is invalid: allowed 1 to 1024\n", o.threads);
    return 2;
  }
  if (o.threads > 0) omp_set_num_threads(o.threads);

  try {
    prepare_output_folder(o.out_dir, o.force);
    write_file_atomically(o.out_dir + "/scenario.json", to_json(scenario));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    return 2;
  }

  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(scenario);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    return 2;
  }
  const auto& m = sim->mesh();
  if (!o.quiet)
    std::fprintf(stderr, "sulci run: %d x %d x %d nodes, %zu tetrahedra, lambda = (%g, %g), K = %g, %d threads\n",
                 m.nx, m.ny, m.nz, m.tets.size(), scenario.load.lambda_x, scenario.load.lambda_y,
                 scenario.material.K, omp_get_max_threads());

  // Frames: one renderer and camera for the whole run, frames numbered in order.
  std::unique_ptr<FrameRenderer> frames;
  std::int64_t frame_index = 0;
  if (o.frames_every > 0) {
    try {
      std::filesystem::create_directories(o.out_dir + "/frames");
      frames = std::make_unique<FrameRenderer>(o.frame);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sulci run: cannot render frames: %s\n", e.what());
      return 2;
    }
  }
  auto write_frame = [&] {
    char name[64];
    std::snprintf(name, sizeof name, "/frames/frame_%06lld.png", static_cast<long long>(frame_index));
    try {
      write_png(o.out_dir + name, frames->render(make_surface_snapshot(*sim)));
      ++frame_index;
    } catch (const OutputError& e) {
      std::fprintf(stderr, "\nsulci run: %s (the run goes on)\n", e.what());
    }
  };
  if (frames) write_frame();

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  const std::string csv_path = o.out_dir + "/energy.csv";
  const std::string ckpt_path = o.out_dir + "/state.ckpt";
  EnergyLog log;
  Diagnostics last = sim->diagnostics();
  log.add(last);
  ProgressBar bar(scenario.run.steps, o.quiet);
  const auto start = std::chrono::steady_clock::now();
  auto last_flush = start;
  int exit_code = 0;
  const char* stop_reason = "reached run.steps";

  std::size_t faults_reported = 0;
  while (sim->step_count() < scenario.run.steps) {
    double residual = 0.0;
    bool diverged = false;
    try {
      residual = sim->advance(1);
    } catch (const SimulationFault& e) {
      std::fprintf(stderr, "\nsulci run: %s\n", e.what());
      diverged = true;
    }
    for (; faults_reported < sim->faults().size(); ++faults_reported) {
      const FaultEvent& f = sim->faults()[faults_reported];
      std::fprintf(stderr, "\nsulci run: step %lld: %s; rolled back to step %lld, time step now %g x dynamics.dt_factor\n",
                   static_cast<long long>(f.step), f.reason.c_str(), static_cast<long long>(f.rolled_back_to),
                   f.new_dt_scale);
    }
    const bool converged = scenario.run.tolerance > 0 && residual < scenario.run.tolerance && !diverged;
    const bool interrupted = g_signal.load() != 0;
    const bool at_output = sim->step_count() % scenario.output.every == 0 ||
                           sim->step_count() == scenario.run.steps;
    if (at_output || converged || diverged || interrupted) {
      last = sim->diagnostics();
      log.add(last);
      bar.update(sim->step_count(), status_text(last));
      const auto now = std::chrono::steady_clock::now();
      if (now - last_flush > std::chrono::seconds(2)) {
        try {
          log.write(csv_path);
        } catch (const OutputError& e) {
          std::fprintf(stderr, "\nsulci run: %s (the run goes on)\n", e.what());
        }
        last_flush = now;
      }
    }
    if (frames && !diverged && sim->step_count() % o.frames_every == 0) write_frame();
    if (diverged) {
      stop_reason = "stopped: repeated numerical faults (try a smaller dynamics.dt_factor)";
      exit_code = 3;
      break;
    }
    if (converged) {
      stop_reason = "converged: residual below run.tolerance";
      break;
    }
    if (interrupted) {
      stop_reason = g_signal.load() == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM";
      exit_code = 130;
      break;
    }
  }
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int write_failures = 0;
  try {
    log.write(csv_path);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    ++write_failures;
  }
  {
    // The state is always a good one: faults roll back before they are kept.
    try {
      save_checkpoint(ckpt_path, *sim);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "sulci run: %s\n", e.what());
      ++write_failures;
    }
  }
  if (!o.quiet) {
    std::fprintf(stderr, "sulci run: %s after %lld steps in %.1f s (%.1f steps/s); U/U_ref = %.6f\n",
                 stop_reason, static_cast<long long>(sim->step_count()), seconds,
                 double(sim->step_count()) / std::max(seconds, 1e-9), last.energy / last.energy_ref);
    std::fprintf(stderr, "sulci run: results in %s/ (energy.csv, scenario.json, state.ckpt)\n",
                 o.out_dir.c_str());
  }
  if (write_failures && exit_code == 0) exit_code = 4;
  return exit_code;
}

}  // namespace sulci
