#include "app/run_command.h"

#include <omp.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/frame_record.h"
#include "app/output_folder.h"
#include "app/progress_bar.h"
#include "app/run_records.h"
#include "app/thread_option.h"
#include "common/atomic_file.h"
#include "common/png_image.h"
#include "sim/analysis/sulcus_analysis.h"
#include "sim/analysis/surface_snapshot_builder.h"
#include "sim/dynamics/simulation.h"
#include "sim/io/checkpoint.h"
#include "sim/io/energy_log.h"
#include "sim/io/vtu_export.h"
#include "sim/protocol/protocol_runner.h"
#include "sim/protocol/run_driver.h"

namespace sulci {

namespace {

std::atomic<int> g_signal{0};
void on_signal(int sig) {
  g_signal.store(sig);
}

// The signals that end a run with a final checkpoint; exit code 128 + signal.
// SIGPIPE too: the reader of the run's output went away (`... | head`).
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};

// From the first moment of a run or resume: a stop signal is noted and
// acted on after the next step, with a final checkpoint.
void catch_stop_signals() {
  for (const int sig : kStopSignals) {
    // SIGHUP ignored when the program started (nohup) stays ignored.
    // SIGINT and SIGQUIT are caught even then: a script's background jobs
    // start with them ignored, and a user who sends one means to stop.
    struct sigaction now {};
    if (sig == SIGHUP && sigaction(sig, nullptr, &now) == 0 && now.sa_handler == SIG_IGN) continue;
    std::signal(sig, on_signal);
  }
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    case SIGPIPE:
      return "SIGPIPE";
    default:
      return "SIGQUIT";
  }
}

std::string status_text(const Diagnostics& d) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "U/Uref=%.6f residual=%.3g contacts=%lld", d.energy / d.energy_ref,
                d.residual, static_cast<long long>(d.contacts));
  return buf;
}

// A mesh as --from's refusal names it: kind, node counts, spacing, box.
std::string describe_mesh(const MeshSpec& m) {
  // Appended piece by piece: GCC 12 sees a false overlap in "..." + string.
  std::string text = "\"";
  text += mode_name(m.kind);
  text += "\" " + std::to_string(m.nx) + " x " + std::to_string(m.ny) + " x " +
          std::to_string(m.nz) + " nodes, a = " + format_number(m.a) + ", sides " +
          format_number(m.side_x) + " x " + format_number(m.side_y) + " h";
  return text;
}

// Where a run writes and how it reports; shared by run and resume.
struct RunContext {
  const char* who;
  std::string out_dir;
  bool quiet = false;
  std::int64_t frames_every = 0;
  FrameOptions frame;
  std::int64_t vtu_every = 0;
  bool vtu_float32 = false;
};

// vtu/series.json: how the run writes its time series, so resume goes on alike.
std::string series_record_json(std::int64_t every, bool float32) {
  return "{\n  \"every\": " + std::to_string(every) + ",\n  \"format\": \"" +
         (float32 ? "binary-float32" : "binary") + "\"\n}\n";
}

// Its "every" and precision; every = 0 if the text is not a record this
// program writes.
std::int64_t parse_series_record(const std::string& text, bool* float32) {
  const std::string head = "{\n  \"every\": ";
  if (text.compare(0, head.size(), head) != 0) return 0;
  std::int64_t every = 0;
  std::size_t k = head.size();
  for (; k < text.size() && k < head.size() + 13 && text[k] >= '0' && text[k] <= '9'; ++k)
    every = every * 10 + (text[k] - '0');
  for (const bool single : {false, true})
    if (every > 0 && text == series_record_json(every, single)) {
      *float32 = single;
      return every;
    }
  return 0;
}

// series.pvd: a VTK collection of the time series' files up to a step, each
// at its step, so ParaView plays the run.
std::string series_pvd_text(const FrameLedger& series, std::int64_t up_to_step) {
  std::string out =
      std::string(kVtuSignature) +
      " type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const std::int64_t index : series.indices(up_to_step))
    out += "<DataSet timestep=\"" + std::to_string(index * series.every()) +
           "\" group=\"\" part=\"0\" file=\"vtu/" + vtu_file_name(index) + "\"/>\n";
  out += "</Collection>\n</VTKFile>\n";
  return out;
}

// Steps `sim` through its protocol (at most scenario.run.steps), logging
// every output.every steps and at the end of each stage, and writes
// energy.csv, protocol.csv and state.ckpt at the end (and the tables every
// few seconds).
int execute_run(Simulation& sim, std::unique_ptr<ProtocolRunner> protocol, EnergyLog& log,
                StepTable& stages, FrameLedger& ledger, FrameLedger& series, const RunContext& c) {
  // From here on an interruption ends the run with a final checkpoint.
  // The handlers (installed as the command starts, so a signal during
  // set-up is not lost either) stay until the final files are written, so
  // a second signal cannot cut that write short.
  catch_stop_signals();
  const Scenario& scenario = sim.scenario();
  const auto& m = sim.mesh();
  if (!c.quiet)
    std::fprintf(stderr,
                 "%s: %d x %d x %d nodes, %zu tetrahedra, lambda = (%g, %g), K = %g, %d threads, "
                 "about %.0f MB\n",
                 c.who, m.nx, m.ny, m.nz, m.tets.size(), sim.state().lambda_x, sim.state().lambda_y,
                 scenario.material.K, omp_get_max_threads(),
                 estimated_memory_bytes(scenario) / 1e6);

  // Frames: one renderer and camera for the whole run, frames numbered in order.
  std::unique_ptr<FrameRenderer> frames;
  std::int64_t frame_index = 0;
  int frame_failures = 0;  // a frame not written ends the run with exit code 4
  if (c.frames_every > 0) {
    try {
      std::filesystem::create_directories(c.out_dir + "/frames");
      frames = std::make_unique<FrameRenderer>(c.frame);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: cannot render frames: %s\n", c.who, e.what());
      return 2;
    }
  }
  // Frame k shows step k * frames_every, so a resumed run numbers them as
  // the uninterrupted one; frames/frames.json keeps how they are drawn.
  auto write_frame = [&] {
    frame_index = sim.step_count() / c.frames_every;
    const std::string name = "/frames/" + frame_file_name(frame_index);
    try {
      const std::string png = encode_png(frames->render(make_surface_snapshot(sim)));
      write_file_atomically(c.out_dir + name, png);
      ledger.add(frame_index, png);
      FrameRecord record{c.frames_every, c.frame};
      record.options.frame_height = frames->framed_height();
      ledger.set_record(frame_record_json(record), c.frames_every);
      write_file_atomically(c.out_dir + "/frames/frames.json", ledger.record_text());
    } catch (const std::exception& e) {  // an unwritable file or a frame GL cannot draw
      std::fprintf(stderr, "\n%s: %s (the run goes on)\n", c.who, e.what());
      ++frame_failures;
    }
  };
  if (frames && sim.step_count() % c.frames_every == 0) write_frame();

  // The VTU time series: vtu/state_k.vtu holds step k * vtu_every, and
  // series.pvd lists the files up to the current step (after a rollback
  // too, so it never names a state the run went back on).
  const std::string pvd_path = c.out_dir + "/series.pvd";
  auto write_pvd = [&] {
    try {
      check_replaceable(pvd_path, kVtuSignature, "a VTK file");
      write_file_atomically(pvd_path, series_pvd_text(series, sim.step_count()));
    } catch (const OutputError& e) {
      std::fprintf(stderr, "\n%s: %s (the run goes on)\n", c.who, e.what());
      ++frame_failures;
    }
  };
  auto write_series_file = [&] {
    const std::int64_t index = sim.step_count() / c.vtu_every;
    const std::string path = c.out_dir + "/vtu/" + vtu_file_name(index);
    try {
      sim.evaluate_forces();  // the self-contact flags of this state
      const std::string bytes =
          vtu_text(sim, c.vtu_float32 ? VtuFormat::kBinaryFloat32 : VtuFormat::kBinary);
      check_replaceable(path, kVtuSignature, "a VTK file");
      write_file_atomically(path, bytes);
      series.add(index, bytes);
      series.set_record(series_record_json(c.vtu_every, c.vtu_float32), c.vtu_every);
      write_file_atomically(c.out_dir + "/vtu/series.json", series.record_text());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "\n%s: %s (the run goes on)\n", c.who, e.what());
      ++frame_failures;
      return;
    }
    write_pvd();
  };
  // output.stage_states: the stages folder is made (or found a folder, not
  // a link) before the first step, as frames/ and vtu/ are.
  const std::string stages_dir = c.out_dir + "/stages";
  if (scenario.output.stage_states && scenario.protocol.kind != ProtocolKind::kSteps) {
    std::error_code ec;
    std::filesystem::create_directory(stages_dir, ec);
    if (!std::filesystem::is_directory(std::filesystem::symlink_status(stages_dir, ec))) {
      std::fprintf(stderr,
                   "%s: cannot keep stage states: %s is not a folder (a file, a link or a special "
                   "file is in its place); allowed: a folder, or no such entry\n",
                   c.who, stages_dir.c_str());
      return 2;
    }
  }
  if (c.vtu_every > 0) {
    std::error_code ec;
    std::filesystem::create_directories(c.out_dir + "/vtu", ec);
    if (ec) {
      std::fprintf(stderr, "%s: cannot create %s/vtu: %s\n", c.who, c.out_dir.c_str(),
                   ec.message().c_str());
      return 2;
    }
    if (sim.step_count() % c.vtu_every == 0)
      write_series_file();
    else
      write_pvd();  // a resumed run: the files up to its checkpoint
  }

  const bool staged = scenario.protocol.kind != ProtocolKind::kSteps;
  const std::string protocol_path = c.out_dir + "/protocol.csv";
  const std::string csv_path = c.out_dir + "/energy.csv";
  const std::string ckpt_path = c.out_dir + "/state.ckpt";
  // status.txt says how the run ended, for sulci collect; "running" until then
  // (a run killed without a handler, SIGKILL or a power cut, leaves it so).
  const std::string status_path = c.out_dir + "/status.txt";
  try {
    write_file_atomically(status_path, "running\n");
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", c.who, e.what());
    return 2;
  }
  Diagnostics last = measure_state(sim);
  const std::int64_t first_step = sim.step_count();
  ProgressBar bar(scenario.run.steps, c.quiet);
  const auto start = std::chrono::steady_clock::now();
  auto last_flush = start;
  int exit_code = 0;
  std::string stop_reason = "reached run.steps";
  int write_failures = 0;
  auto write_checkpoint = [&]() {
    try {
      // The state is always a good one: faults roll back before they are kept.
      // With the fingerprints of the tables and frames as they stand, so
      // resume can tell the run's own folder from an edited one.
      save_checkpoint(
          ckpt_path, sim,
          run_records(log, staged ? &stages : nullptr, &ledger, sim.step_count(), &series));
      return true;
    } catch (const OutputError& e) {
      std::fprintf(stderr, "\n%s: %s\n", c.who, e.what());
      return false;
    }
  };
  auto last_checkpoint = start;
  auto write_csv = [&](bool final) {
    try {
      log.write(csv_path);
      if (staged) stages.write(protocol_path);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "\n%s: %s%s\n", c.who, e.what(), final ? "" : " (the run goes on)");
      write_failures += final;
    }
  };

  // A fresh run keeps its starting state at once, so a run killed before
  // its first periodic checkpoint resumes too.
  if (!std::filesystem::exists(ckpt_path)) {
    write_csv(false);
    write_checkpoint();
  }
  RunDriver driver(sim, std::move(protocol));
  const ProtocolRunner& runner = *driver.protocol();
  // output.stage_states: the state as a stage ended, a checkpoint that
  // sulci run --from reads; one not written ends the run with exit code 4.
  int stage_failures = 0;
  auto write_stage_state = [&](const ProtocolPoint& p) {
    const DynamicState* ended = runner.ended_state();
    if (!ended) return;
    const std::string path = stages_dir + "/" + stage_file_name(p.stage);
    try {
      check_replaceable(path, kCheckpointSignature, "a Sulci checkpoint");
      write_file_atomically(path, encode_checkpoint(sim.scenario(), *ended, *ended, {}));
    } catch (const OutputError& e) {
      std::fprintf(stderr, "\n%s: %s (the run goes on)\n", c.who, e.what());
      ++stage_failures;
    }
  };
  while (sim.step_count() < scenario.run.steps && !driver.protocol_done()) {
    const StepEvents e = driver.step();
    if (e.stopped) std::fprintf(stderr, "\n%s: %s\n", c.who, e.stop_message.c_str());
    for (const FaultEvent& f : e.faults)
      std::fprintf(
          stderr,
          "\n%s: step %lld: %s; rolled back to step %lld, time step now %g x dynamics.dt_factor\n",
          c.who, static_cast<long long>(f.step), f.reason.c_str(),
          static_cast<long long>(f.rolled_back_to), f.new_dt_scale);
    // A rollback returns to a state whose rows are already written: drop the later ones.
    const bool rolled_back = e.rolled_back, stopped = e.stopped;
    if (rolled_back) {
      log.truncate_after(sim.step_count());
      stages.truncate_after(sim.step_count());
      if (c.vtu_every > 0) write_pvd();
    }
    if (e.stage_ended && staged) {
      const ProtocolPoint& p = *e.stage_ended;
      stages.add_row(ProtocolRunner::format_point(p));
      if (scenario.output.stage_states) write_stage_state(p);
      if (!c.quiet)
        std::fprintf(stderr,
                     "\n%s: stage %lld/%zu (%s) lambda_x %.4f %s after %lld steps, U/U_ref %.6f\n",
                     c.who, static_cast<long long>(p.stage + 1), runner.stages().size(),
                     p.phase.c_str(), p.state.lambda_x, p.relaxed ? "relaxed" : "capped",
                     static_cast<long long>(p.steps), p.state.energy / p.state.energy_ref);
    }
    const bool converged = e.finished;
    const bool interrupted = g_signal.load() != 0;
    const bool at_output =
        sim.step_count() % scenario.output.every == 0 || sim.step_count() == scenario.run.steps;
    // An interruption adds no row: a resumed run then writes the same file
    // as an uninterrupted one.
    if (!rolled_back && (at_output || converged)) {
      last = measure_state(sim);
      log.add(last);
      bar.update(sim.step_count(), status_text(last));
      const auto now = std::chrono::steady_clock::now();
      if (now - last_flush > std::chrono::seconds(2)) {
        write_csv(false);
        last_flush = now;
      }
    }
    if (frames && !rolled_back && sim.step_count() % c.frames_every == 0) write_frame();
    if (c.vtu_every > 0 && !rolled_back && sim.step_count() % c.vtu_every == 0) write_series_file();
    // Periodic checkpoints, by steps and by wall time, with the tables first:
    // a run killed by any means resumes from the last one.
    const OutputSpec& out = scenario.output;
    const auto now = std::chrono::steady_clock::now();
    const bool by_steps = out.checkpoint_every > 0 && sim.step_count() % out.checkpoint_every == 0;
    const bool by_time =
        out.checkpoint_seconds > 0 &&
        std::chrono::duration<double>(now - last_checkpoint).count() >= out.checkpoint_seconds;
    if (!rolled_back && !stopped && !converged && !interrupted && (by_steps || by_time)) {
      write_csv(false);
      write_checkpoint();
      last_checkpoint = last_flush = now;
    }
    if (stopped) {
      stop_reason = "stopped: repeated numerical faults (try a smaller dynamics.dt_factor)";
      exit_code = 3;
      break;
    }
    if (converged) {
      stop_reason = staged ? "protocol \"" + mode_name(scenario.protocol.kind) + "\" finished"
                           : std::string("converged: residual below run.tolerance");
      break;
    }
    if (interrupted) {
      stop_reason = std::string("interrupted by ") + signal_name(g_signal.load());
      exit_code = 128 + g_signal.load();
      break;
    }
  }
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  write_csv(true);
  if (!write_checkpoint()) ++write_failures;
  // A closed output pipe is not a reason to lose the last messages' files:
  // writes to it fail quietly from here on.
  for (const int sig : kStopSignals) std::signal(sig, sig == SIGPIPE ? SIG_IGN : SIG_DFL);
  if (!c.quiet) {
    const double done = double(sim.step_count() - first_step);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::fprintf(stderr,
                 "%s: %s at step %lld after %.1f s (%.1f steps/s); U/U_ref = %.6f; peak memory "
                 "%.0f MB\n",
                 c.who, stop_reason.c_str(), static_cast<long long>(sim.step_count()), seconds,
                 done / std::max(seconds, 1e-9), last.energy / last.energy_ref,
                 double(usage.ru_maxrss) * 1024.0 / 1e6);
    std::fprintf(stderr, "%s: results in %s/ (energy.csv, %sscenario.json, state.ckpt%s%s%s)\n",
                 c.who, c.out_dir.c_str(), staged ? "protocol.csv, " : "",
                 frames ? ", frames/" : "", c.vtu_every > 0 ? ", series.pvd, vtu/" : "",
                 scenario.output.stage_states && staged ? ", stages/" : "");
  }
  if ((write_failures || frame_failures || stage_failures) && exit_code == 0) exit_code = 4;
  if (frame_failures && !c.quiet)
    std::fprintf(stderr, "%s: %d frames could not be written\n", c.who, frame_failures);
  if (stage_failures)
    std::fprintf(stderr, "%s: %d stage states could not be written\n", c.who, stage_failures);
  const char* status = exit_code == 0   ? "finished"
                       : exit_code == 3 ? "fault"
                       : exit_code == 4 ? "unwritten"
                                        : "interrupted";
  try {
    write_file_atomically(status_path, std::string(status) + "\n");
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", c.who, e.what());
    if (exit_code == 0) exit_code = 4;
  }
  return exit_code;
}

}  // namespace

int run_command(const RunOptions& o) {
  catch_stop_signals();
  Scenario scenario;
  try {
    scenario = load_scenario_file(o.scenario_path);
    apply_overrides(scenario, o.overrides);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    return 2;
  }
  if (!set_threads(o.threads, "sulci run")) return 2;
  // --from: the saved state is read and its mesh checked before anything is written.
  const bool from = !o.from.empty();
  Checkpoint source;
  if (from) {
    try {
      source = load_checkpoint(o.from);
    } catch (const CheckpointError& e) {
      std::fprintf(stderr, "sulci run: --from: %s\n", e.what());
      return 2;
    }
    if (!(source.scenario.mesh == scenario.mesh)) {
      std::fprintf(stderr,
                   "sulci run: --from %s holds a state of mesh %s, but %s asks for mesh %s; "
                   "allowed: a scenario with the checkpoint's mesh (sulci refine carries a state "
                   "onto a finer lattice)\n",
                   o.from.c_str(), describe_mesh(source.scenario.mesh).c_str(),
                   o.scenario_path.c_str(), describe_mesh(scenario.mesh).c_str());
      return 2;
    }
  }
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<ProtocolRunner> protocol;
  try {
    sim = std::make_unique<Simulation>(scenario);
    if (from) {
      // A new run: step 0, at rest, no faults, the full time step, the
      // first stage, no mold; only the positions and the stretch are taken.
      DynamicState start = sim->state();
      start.x = source.state.x;
      start.v.assign(start.x.size(), 0.0);
      start.lambda_x = source.state.lambda_x;
      start.lambda_y = source.state.lambda_y;
      sim->restore(start);
    }
    protocol = std::make_unique<ProtocolRunner>(
        *sim, from ? ProtocolRunner::Start::kGivenPositions : ProtocolRunner::Start::kResume);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    return 2;
  }
  // --force clears the folder's own files: a start among them would be lost.
  if (from && o.force) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path start = fs::weakly_canonical(o.from, ec).parent_path();
    const fs::path out = fs::weakly_canonical(o.out_dir, ec);
    if (!ec && (start == out || start == out / "stages")) {
      std::fprintf(stderr,
                   "sulci run: --from %s lies in the output folder %s, whose run files --force "
                   "removes; allowed: a state outside it (copy it elsewhere first)\n",
                   o.from.c_str(), o.out_dir.c_str());
      return 2;
    }
  }
  try {
    hold_output_folder(o.out_dir);
    prepare_output_folder(o.out_dir, o.force, run_folder_contents());
    write_file_atomically(o.out_dir + "/scenario.json", to_json(scenario));
    // Where the run started, beside (not in) scenario.json, which resume
    // compares with the checkpoint's scenario.
    if (from)
      write_file_atomically(o.out_dir + "/from.txt",
                            std::filesystem::absolute(o.from).lexically_normal().string() +
                                "\nstep " + std::to_string(source.state.step) + " lambda_x " +
                                format_number(source.state.lambda_x) + " lambda_y " +
                                format_number(source.state.lambda_y) + "\n");
  } catch (const OutputError& e) {
    std::fprintf(stderr, "sulci run: %s\n", e.what());
    return 2;
  }
  if (from && !o.quiet)
    std::fprintf(stderr,
                 "sulci run: starting from the positions of %s (its step %lld, lambda = (%g, "
                 "%g))\n",
                 o.from.c_str(), static_cast<long long>(source.state.step), source.state.lambda_x,
                 source.state.lambda_y);
  EnergyLog log;
  StepTable stages(ProtocolRunner::csv_header());
  log.add(measure_state(*sim));
  FrameLedger ledger, series("vtu", "vtu", vtu_index_of);
  return execute_run(
      *sim, std::move(protocol), log, stages, ledger, series,
      {"sulci run", o.out_dir, o.quiet, o.frames_every, o.frame, o.vtu_every, o.vtu_float32});
}

int resume_command(const ResumeOptions& o) {
  catch_stop_signals();
  const char* who = "sulci resume";
  if (!set_threads(o.threads, who)) return 2;
  // A run's own files are regular files: a link or a special file in their
  // place is not read, and would not be written at the end.
  {
    std::vector<std::string> names = run_folder_contents().files;
    names.push_back("frames");
    names.push_back("frames/frames.json");
    names.push_back("vtu");
    names.push_back("vtu/series.json");
    names.push_back("stages");
    for (const std::string& name : names) {
      struct stat st;
      const std::string path = o.dir + "/" + name;
      if (::lstat(path.c_str(), &st) != 0) continue;
      const bool folder = name == "frames" || name == "vtu" || name == "stages";
      if (folder ? !S_ISDIR(st.st_mode) : !S_ISREG(st.st_mode)) {
        std::fprintf(stderr,
                     "%s: %s is %s, not one of the run's own %s; allowed: the %s a run writes\n",
                     who, path.c_str(),
                     S_ISLNK(st.st_mode)   ? "a symbolic link"
                     : S_ISREG(st.st_mode) ? "a regular file"
                                           : "a special file",
                     folder ? "folders" : "files", folder ? "folder" : "regular file");
        return 2;
      }
    }
  }
  if (!std::filesystem::is_directory(o.dir)) {
    std::fprintf(stderr, "%s: \"%s\" is not a run's output folder\n", who, o.dir.c_str());
    return 2;
  }
  try {
    hold_output_folder(o.dir);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  if (!std::filesystem::exists(o.dir + "/state.ckpt") &&
      std::filesystem::exists(o.dir + "/scenario.json")) {
    // A run started --from names its start in from.txt's first line.
    std::string from_text, from_option;
    if (read_whole_file(o.dir + "/from.txt", &from_text) && !from_text.empty() &&
        from_text[0] != '\n')
      from_option = " --from " + from_text.substr(0, from_text.find('\n'));
    std::fprintf(stderr,
                 "%s: %s holds no state.ckpt: the run stopped before it kept its first state; "
                 "start it again with sulci run %s/scenario.json%s --out %s --force\n",
                 who, o.dir.c_str(), o.dir.c_str(), from_option.c_str(), o.dir.c_str());
    return 2;
  }
  Checkpoint c;
  Scenario checkpointed;
  try {
    c = load_checkpoint(o.dir + "/state.ckpt");
    checkpointed = c.scenario;
    if (o.steps >= 0 && o.steps < c.state.step)
      throw ScenarioError("--steps " + std::to_string(o.steps) + " is below the step the run has " +
                          "reached (" + std::to_string(c.state.step) + "); allowed: at least " +
                          std::to_string(c.state.step));
    if (o.steps >= 0) apply_override(c.scenario, "run.steps=" + std::to_string(o.steps));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  // Temporaries of a write that a kill cut short are not part of the run.
  remove_stale_temporaries(o.dir, run_folder_contents());
  // The folder is checked as a whole: its scenario, checkpoint and tables
  // must be of one run and agree on where it stands.
  std::string json, csv, error;
  if (!read_whole_file(o.dir + "/scenario.json", &json)) {
    std::fprintf(stderr, "%s: %s/scenario.json cannot be read\n", who, o.dir.c_str());
    return 2;
  }
  try {
    // run.steps only says where to stop: a resume --steps that was refused
    // or killed before its first checkpoint may have left another one.
    Scenario listed = parse_scenario(json, o.dir + "/scenario.json");
    listed.run.steps = checkpointed.run.steps;
    const std::string ours = to_json(checkpointed), theirs = to_json(listed);
    if (ours != theirs) {
      std::size_t at = 0;
      while (at < ours.size() && at < theirs.size() && ours[at] == theirs[at]) ++at;
      const std::size_t line = ours.rfind('\n', at) + 1;
      std::fprintf(stderr,
                   "%s: %s/scenario.json and state.ckpt are of different runs: the checkpoint "
                   "has %s\n",
                   who, o.dir.c_str(), ours.substr(line, ours.find('\n', at) - line).c_str());
      return 2;
    }
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  EnergyLog log;
  error = "cannot be read";
  if (!read_whole_file(o.dir + "/energy.csv", &csv) || !log.parse(csv, c.state.step, &error)) {
    std::fprintf(stderr, "%s: %s/energy.csv: %s\n", who, o.dir.c_str(), error.c_str());
    return 2;
  }
  const std::int64_t every = c.scenario.output.every;
  const std::int64_t want = c.state.step - c.state.step % every;
  if (log.size() == 0 || log.rows().front().rfind("0,", 0) != 0 || log.last_step() < want) {
    std::fprintf(stderr,
                 "%s: %s/energy.csv does not match state.ckpt: it must hold the rows from step 0 "
                 "to step %lld (the checkpoint's step %lld), but its last row up to there is at "
                 "step %lld\n",
                 who, o.dir.c_str(), static_cast<long long>(want),
                 static_cast<long long>(c.state.step), static_cast<long long>(log.last_step()));
    return 2;
  }
  StepTable stages(ProtocolRunner::csv_header());
  const bool staged = c.scenario.protocol.kind != ProtocolKind::kSteps;
  if (staged) {
    std::string text;
    error = "cannot be read";
    if (!read_whole_file(o.dir + "/protocol.csv", &text) ||
        !stages.parse(text, c.state.step, &error)) {
      std::fprintf(stderr, "%s: %s/protocol.csv: %s\n", who, o.dir.c_str(), error.c_str());
      return 2;
    }
    if (std::int64_t(stages.size()) != c.state.protocol_stage) {
      std::fprintf(stderr,
                   "%s: %s/protocol.csv does not match state.ckpt: it holds %zu ended stages up "
                   "to step %lld, the checkpoint stands in stage %lld\n",
                   who, o.dir.c_str(), stages.size(), static_cast<long long>(c.state.step),
                   static_cast<long long>(c.state.protocol_stage + 1));
      return 2;
    }
  }
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<ProtocolRunner> protocol;
  try {
    sim = std::make_unique<Simulation>(c.scenario);
    sim->restore(c.state, &c.last_good);
    protocol = std::make_unique<ProtocolRunner>(*sim);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  if (!o.quiet)
    std::fprintf(stderr, "%s: continuing %s from step %lld to %lld\n", who, o.dir.c_str(),
                 static_cast<long long>(c.state.step),
                 static_cast<long long>(c.scenario.run.steps));
  // Frames go on as the run drew them, or stop with --frames 0; a run that
  // drew none may start with --frames N.
  RunContext context{who, o.dir, o.quiet, 0, {}, 0, false};
  FrameLedger ledger, series("vtu", "vtu", vtu_index_of);
  std::string record_text;
  if (read_whole_file(o.dir + "/frames/frames.json", &record_text)) {
    FrameRecord record;
    if (!parse_frame_record(record_text, &record, &error) ||
        !ledger.load(o.dir, record_text, record.every, c.state.step, &error)) {
      std::fprintf(stderr, "%s: %s/frames/frames.json %s\n", who, o.dir.c_str(), error.c_str());
      return 2;
    }
    context.frames_every = record.every;
    context.frame = record.options;
    if (o.frames_every > 0 && o.frames_every != record.every) {
      std::fprintf(stderr,
                   "%s: --frames %lld differs from the run's frames, one every %lld steps "
                   "(%s/frames/frames.json); allowed: %lld, or 0 to stop drawing them\n",
                   who, static_cast<long long>(o.frames_every),
                   static_cast<long long>(record.every), o.dir.c_str(),
                   static_cast<long long>(record.every));
      return 2;
    }
  }
  if (o.frames_every >= 0) context.frames_every = o.frames_every;
  // The VTU time series likewise.
  std::string series_text;
  if (read_whole_file(o.dir + "/vtu/series.json", &series_text)) {
    const std::int64_t series_every = parse_series_record(series_text, &context.vtu_float32);
    error = "is not a record of a VTU time series";
    if (series_every == 0 || !series.load(o.dir, series_text, series_every, c.state.step, &error)) {
      std::fprintf(stderr, "%s: %s/vtu/series.json %s\n", who, o.dir.c_str(), error.c_str());
      return 2;
    }
    context.vtu_every = series_every;
    if (o.vtu_every > 0 && o.vtu_every != series_every) {
      std::fprintf(stderr,
                   "%s: --vtu-every %lld differs from the run's time series, one file every %lld "
                   "steps (%s/vtu/series.json); allowed: %lld, or 0 to stop writing them\n",
                   who, static_cast<long long>(o.vtu_every), static_cast<long long>(series_every),
                   o.dir.c_str(), static_cast<long long>(series_every));
      return 2;
    }
  }
  if (o.vtu_every >= 0) context.vtu_every = o.vtu_every;
  // The tables and frames must be the ones the checkpoint's run wrote, row
  // for row and frame for frame (checkpoints of version 4 keep their digests).
  if (c.has_records &&
      !same_run_records(
          c.records, run_records(log, staged ? &stages : nullptr, &ledger, c.state.step, &series),
          &error)) {
    std::fprintf(stderr, "%s: %s does not match state.ckpt: %s/%s\n", who, o.dir.c_str(),
                 o.dir.c_str(), error.c_str());
    return 2;
  }
  // The row a run adds where it reached run.steps, off the output cadence,
  // is not one the longer run writes: drop it, so the folder ends as one run's.
  if (c.scenario.run.steps > c.state.step && c.state.step % every != 0 &&
      log.last_step() == c.state.step)
    log.truncate_after(c.state.step - 1);
  // Only now, every check passed: the scenario the run goes on with.
  try {
    write_file_atomically(o.dir + "/scenario.json", to_json(c.scenario));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  return execute_run(*sim, std::move(protocol), log, stages, ledger, series, context);
}

}  // namespace sulci
