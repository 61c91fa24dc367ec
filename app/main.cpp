// sulci: the headless command line of the surface-sulci simulator.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "app/analyse_command.h"
#include "app/cli_checks.h"
#include "app/export_command.h"
#include "app/frame_options_cli.h"
#include "app/gui/gui_app.h"
#include "app/movie_command.h"
#include "app/refine_command.h"
#include "app/render_command.h"
#include "app/run_command.h"
#include "app/scan_command.h"
#include "app/stability_command.h"
#include "app/sweep_command.h"
#include "sim/scenario/scenario.h"

constexpr std::int64_t kMaxFramesEvery = 1000000000000;

int main(int argc, char** argv) {
  // OpenMP reads its thread count from the environment before any --threads:
  // bound it as --threads is bounded (a huge one would exhaust the stacks).
  if (const char* env = std::getenv("OMP_NUM_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end == env || *end != '\0' || n < 1 || n > 1024) {
      std::fprintf(stderr, "sulci: OMP_NUM_THREADS = \"%s\" is invalid: allowed 1 to 1024\n", env);
      return 2;
    }
  }
  CLI::App app{
      "Sulci: simulates surface sulci, the cusped folds of a soft elastic layer squeezed sideways\n"
      "(Tallinen, Biggins & Mahadevan, PRL 2013)."};
  app.require_subcommand(0, 1);
  // No subcommand: the interactive window.
  sulci::GuiOptions gui;
  app.add_option("--scenario", gui.scenario_path,
                 "Scenario for the window (default: a 64 x 64 x 17 layer at lambda 0.54)");
  app.add_option("--script", gui.script,
                 "Scripted window actions, e.g. \"steps 200; lambda 0.6; screenshot a.png; save "
                 "s.ckpt; quit\"");
  app.add_option("--benchmark-fps", gui.benchmark_seconds,
                 "Measure frames per second for this many seconds, then exit");
  app.add_option("--benchmark-sulci", gui.benchmark_sulci_seconds,
                 "Print the seconds from launch until the first sulcus is counted and until "
                 "the Y's outnumber the I's (giving up after this many seconds), then exit");
  app.add_option("--window-width", gui.width, "Window width (default: the screen's, at most 1920)")
      ->check(sulci::decimal_integer());
  app.add_option("--window-height", gui.height,
                 "Window height (default: the screen's, at most 1200)")
      ->check(sulci::decimal_integer());
  app.add_option("--font-scale", gui.font_scale,
                 "Size of the window's letters and controls, 0.5 to 4 (default 1)");
  app.add_flag("--presentation", gui.presentation,
               "Start in presentation mode: large letters and a wider panel, for a projector");
  app.add_option("--sim-threads", gui.threads,
                 "Simulation threads in the window (default: all cores but one)")
      ->check(sulci::decimal_integer());

  sulci::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "Run a scenario headless; writes energy.csv, scenario.json and state.ckpt to --out");
  run_cmd->add_option("scenario", run.scenario_path, "Scenario file (JSON)")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (must be new or empty unless --force)")
      ->required();
  run_cmd->add_option("--set", run.overrides,
                      "Override a scenario key: section.key=value (repeatable)");
  run_cmd
      ->add_option("--from", run.from,
                   "Start at step 0 from the positions (and stretch) of a saved state "
                   "(STATE.ckpt) of the scenario's mesh, instead of the homogeneous state; "
                   "the scenario gives everything else, its first stage its stretch")
      ->type_name("STATE.ckpt");
  run_cmd->add_option("--threads", run.threads, "Worker threads (default: all cores)")
      ->check(sulci::decimal_integer());
  run_cmd->add_flag("--force", run.force, "Write into an output folder that already holds files");
  run_cmd->add_flag("--quiet", run.quiet, "No progress output");
  sulci::FrameOptionsCli run_frames;
  run_cmd
      ->add_option("--frames", run.frames_every,
                   "Also write DIR/frames/frame_NNNNNN.png every N steps")
      ->check(sulci::decimal_integer());
  run_frames.add_to(run_cmd);
  run_cmd
      ->add_option("--vtu-every", run.vtu_every,
                   "Also write DIR/vtu/state_NNNNNN.vtu every N steps (binary VTU) and the "
                   "collection DIR/series.pvd that lists them, so ParaView plays the run")
      ->check(sulci::decimal_integer());
  run_cmd->add_flag("--vtu-float32", run.vtu_float32,
                    "Those files' real arrays in single precision (about half the size)");
  run_cmd->footer("Scenario keys (JSON sections and --set names):\n" + sulci::scenario_key_help());

  sulci::ResumeOptions resume;
  CLI::App* resume_cmd = app.add_subcommand(
      "resume", "Continue an interrupted run from DIR/state.ckpt, appending to DIR/energy.csv");
  resume_cmd->add_option("dir", resume.dir, "Output folder of an earlier sulci run")->required();
  CLI::Option* resume_steps =
      resume_cmd
          ->add_option("--steps", resume.steps, "New total run.steps (default: the scenario's)")
          ->check(sulci::decimal_integer());
  resume_cmd->add_option("--threads", resume.threads, "Worker threads (default: all cores)")
      ->check(sulci::decimal_integer());
  CLI::Option* resume_frames =
      resume_cmd
          ->add_option("--frames", resume.frames_every,
                       "A frame every N steps (default: as the run drew them; 0: none)")
          ->check(sulci::decimal_integer());
  CLI::Option* resume_vtu =
      resume_cmd
          ->add_option("--vtu-every", resume.vtu_every,
                       "A VTU file every N steps (default: as the run wrote them; 0: none)")
          ->check(sulci::decimal_integer());
  resume_cmd->add_flag("--quiet", resume.quiet, "No progress output");

  std::string ckpt, png;
  sulci::FrameOptionsCli render_frames;
  CLI::App* render_cmd =
      app.add_subcommand("render", "Render a saved state (state.ckpt) offscreen to a PNG");
  render_cmd->add_option("state", ckpt, "Checkpoint written by sulci run")->required();
  render_cmd->add_option("--out", png, "PNG file to write")->required();
  render_frames.add_to(render_cmd);

  std::string movie_dir, movie_out;
  int fps = 30;
  CLI::App* movie_cmd =
      app.add_subcommand("movie", "Encode a run's frames (DIR/frames) into a video with ffmpeg");
  movie_cmd->add_option("dir", movie_dir, "Output folder of sulci run --frames")->required();
  movie_cmd->add_option("--out", movie_out, "Video file to write, e.g. movie.mp4")->required();
  movie_cmd->add_option("--fps", fps, "Frames per second (default 30)")
      ->check(sulci::decimal_integer());

  std::string export_ckpt, export_vtu;
  CLI::App* export_cmd = app.add_subcommand(
      "export", "Write a saved state (state.ckpt) as a VTK .vtu file for ParaView");
  export_cmd->add_option("state", export_ckpt, "Checkpoint written by sulci run")->required();
  export_cmd->add_option("--vtu", export_vtu, "VTU file to write")->required();
  bool export_ascii = false, export_float32 = false;
  export_cmd->add_flag("--ascii", export_ascii,
                       "Write every number as text (default: zlib-compressed binary arrays)");
  export_cmd->add_flag("--float32", export_float32,
                       "Round the real arrays to single precision (binary; about half the size)");

  sulci::RefineOptions refine;
  CLI::App* refine_cmd = app.add_subcommand(
      "refine",
      "Carry a saved state (state.ckpt) onto a lattice with FACTOR times the nodes along x, y "
      "and z in the same box, for sulci run --from");
  refine_cmd->add_option("state", refine.checkpoint, "Checkpoint written by sulci run")->required();
  refine_cmd->add_option("--out", refine.out, "Refined checkpoint to write")->required();
  refine_cmd
      ->add_option("--factor", refine.factor,
                   "Nodes per old node spacing along each axis: 2, 3 or 4 (default 2)")
      ->type_name("FACTOR");
  refine_cmd->add_flag("--force", refine.force,
                       "Replace an existing checkpoint at --out (never the input)");
  refine_cmd->footer(
      "The refined mesh has nx and ny times FACTOR, (nz - 1) FACTOR + 1 layers and a / FACTOR,\n"
      "so the box and the thickness h stay; the sides (mesh.side_x, side_y in h) are kept.\n"
      "Each new node takes the displacement of the old state interpolated in the element of\n"
      "the old reference lattice that holds it. The new checkpoint stands at step 0, at rest,\n"
      "at the state's stretch, its scenario the old one with the new mesh (keys in units of\n"
      "a, as contact.range, now in the new a). A refined state with an inverted element or\n"
      "surface triangles that meet is refused: on a rect lattice FACTOR 3 nests the new\n"
      "elements in the old ones (the energy is kept), while 2 and 4 split them across the\n"
      "old faces, which can turn elements of a sharp fold inside out. It prints the --set\n"
      "keys of the new mesh, for a run from it:\n"
      "  sulci run SCENARIO --from NEW.ckpt --set mesh.nx=... --out DIR");

  sulci::AnalyseOptions analyse;
  CLI::App* analyse_cmd = app.add_subcommand(
      "analyse",
      "Sulcus counts, spacing, a surface profile and energy maps of a saved state (state.ckpt)");
  analyse_cmd->add_option("state", analyse.checkpoint, "Checkpoint written by sulci run")
      ->required();
  analyse_cmd->add_option("--out", analyse.out_dir, "Output folder")->required();
  CLI::Option* profile_y =
      analyse_cmd->add_option("--profile-y", analyse.profile_y,
                              "Reference y of the profile line in units of h (default: mid-box)");
  analyse_cmd
      ->add_option("--map-scale", analyse.map_scale,
                   "Pixels per column cell in energy_map.png (1 to 64; default 4)")
      ->check(sulci::decimal_integer());
  analyse_cmd->add_flag("--force", analyse.force,
                        "Write into an output folder that already holds files");

  sulci::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep",
      "Expand a sweep spec into scenario files and a job list for GNU parallel or a Slurm array");
  sweep_cmd->add_option("spec", sweep.spec_path, "Sweep spec (JSON: base, set, vary)")->required();
  sweep_cmd
      ->add_option("--out", sweep.out_dir, "Folder for jobs/, jobs.txt, slurm.sbatch, sweep.csv")
      ->required();
  sweep_cmd
      ->add_option("--threads-per-job", sweep.threads_per_job,
                   "Threads each job's run uses (default 1)")
      ->check(sulci::decimal_integer());
  sweep_cmd->add_flag("--force", sweep.force, "Write into a folder that already holds files");
  sweep_cmd->footer(
      "Spec: {\"base\": \"scenario.json\", \"set\": {\"run.steps\": 3000},\n"
      "       \"vary\": {\"material.K\": [2, 30], \"load.lambda_x,load.lambda_y\": [0.54, 0.6]}}\n"
      "Keys joined by commas take the same value; the last varied key changes fastest.");

  sulci::ScanOptions scan;
  CLI::App* scan_cmd = app.add_subcommand(
      "scan",
      "Run a scenario's protocol on unit cells of several sides; finds the side of lowest energy");
  scan_cmd->add_option("scenario", scan.scenario_path, "Scenario file (JSON), e.g. a mold protocol")
      ->required();
  scan_cmd->add_option("--sides", scan.sides, "Cell sides in units of h: 2,2.5,3 or from:to:step")
      ->required();
  scan_cmd->add_option("--out", scan.out_dir, "Output folder for scan.csv and scenario.json")
      ->required();
  scan_cmd->add_option("--set", scan.overrides,
                       "Override a scenario key: section.key=value (repeatable)");
  scan_cmd->add_option("--threads", scan.threads, "Worker threads (default: all cores)")
      ->check(sulci::decimal_integer());
  scan_cmd->add_flag("--force", scan.force, "Write into an output folder that already holds files");
  scan_cmd->add_flag("--fixed-spacing", scan.fixed_spacing,
                     "Keep the scenario's in-plane lattice spacing, so the node counts grow with "
                     "the side (default: keep the node counts, so the spacing grows)");

  sulci::StabilityOptions stability;
  CLI::App* stability_cmd = app.add_subcommand(
      "stability",
      "Where the scenario's flat layer turns linearly unstable (its Biot point): the lowest "
      "eigenvalue of the flat state's Hessian crosses zero");
  stability_cmd->add_option("scenario", stability.scenario_path, "Scenario file (JSON)")
      ->required();
  stability_cmd->add_option("--set", stability.overrides,
                            "Override a scenario key: section.key=value (repeatable)");
  stability_cmd->add_option("--ratio", stability.ratio,
                            "Loading path lambda_y = 1 + RATIO (lambda_x - 1): 1 equal "
                            "compression (default), 0 plane strain");
  stability_cmd->add_option("--tolerance", stability.tolerance,
                            "Width of the bracket on lambda_x (default 1e-4)");
  stability_cmd->add_option("--wave", stability.wave,
                            "Only the wave MX,MY (waves along x and y in the box), e.g. 1,0: with "
                            "a deep layer, the half-space's threshold at that wavelength");
  stability_cmd->add_option("--threads", stability.threads, "Worker threads (default: all cores)")
      ->check(sulci::decimal_integer());

  sulci::CollectOptions collect;
  CLI::App* collect_cmd =
      app.add_subcommand("collect", "Merge the results of a sweep's jobs into one CSV table");
  collect_cmd->add_option("dir", collect.dir, "Folder written by sulci sweep")->required();
  collect_cmd->add_option("--out", collect.out, "CSV table to write")->required();
  collect_cmd->add_flag("--stages", collect.stages,
                        "Every protocol.csv row instead of the final energy.csv row");

  auto run_parsed = [&]() -> int {
    std::string error;
    if (run_cmd->parsed()) {
      // Steps between frames: as many as run.steps may hold, at most.
      if (run.frames_every < 0 || run.frames_every > kMaxFramesEvery ||
          !run_frames.resolve(&run.frame, &error)) {
        std::fprintf(
            stderr, "sulci run: %s\n",
            error.empty() ? "--frames is invalid: allowed 0 (none) to 1e12 steps" : error.c_str());
        return 2;
      }
      if (run.vtu_every < 0 || run.vtu_every > kMaxFramesEvery) {
        std::fprintf(stderr, "sulci run: --vtu-every is invalid: allowed 0 (none) to 1e12 steps\n");
        return 2;
      }
      return sulci::run_command(run);
    }
    if (resume_cmd->parsed()) {
      // -1 is how "not given" is held, never a value a user may give.
      if ((resume_frames->count() &&
           (resume.frames_every < 0 || resume.frames_every > kMaxFramesEvery)) ||
          (resume_vtu->count() && (resume.vtu_every < 0 || resume.vtu_every > kMaxFramesEvery)) ||
          (resume_steps->count() && resume.steps < 0)) {
        std::fprintf(stderr,
                     "sulci resume: --frames, --vtu-every and --steps must be >= 0 (--frames and "
                     "--vtu-every at most 1e12)\n");
        return 2;
      }
      return sulci::resume_command(resume);
    }
    if (render_cmd->parsed()) {
      sulci::FrameOptions options;
      if (!render_frames.resolve(&options, &error)) {
        std::fprintf(stderr, "sulci render: %s\n", error.c_str());
        return 2;
      }
      return sulci::render_command(ckpt, png, options);
    }
    if (movie_cmd->parsed()) return sulci::movie_command(movie_dir, movie_out, fps);
    if (sweep_cmd->parsed()) return sulci::sweep_command(sweep);
    if (export_cmd->parsed()) {
      if (export_ascii && export_float32) {
        std::fprintf(stderr, "sulci export: --ascii and --float32 exclude each other\n");
        return 2;
      }
      return sulci::export_command(export_ckpt, export_vtu,
                                   export_ascii     ? sulci::VtuFormat::kAscii
                                   : export_float32 ? sulci::VtuFormat::kBinaryFloat32
                                                    : sulci::VtuFormat::kBinary);
    }
    if (refine_cmd->parsed()) return sulci::refine_command(refine);
    if (analyse_cmd->parsed()) {
      // -1 holds "not given" (mid-box), never a value to give.
      if (profile_y->count() && !(analyse.profile_y >= 0)) {
        std::fprintf(stderr,
                     "sulci analyse: --profile-y = %g is invalid: allowed 0 to the box's "
                     "width in h\n",
                     analyse.profile_y);
        return 2;
      }
      return sulci::analyse_command(analyse);
    }
    if (scan_cmd->parsed()) return sulci::scan_command(scan);
    if (stability_cmd->parsed()) return sulci::stability_command(stability);
    if (collect_cmd->parsed()) return sulci::collect_command(collect);
    if (!(gui.benchmark_seconds >= 0) || !(gui.benchmark_sulci_seconds >= 0) ||
        gui.benchmark_seconds > 1e6 || gui.benchmark_sulci_seconds > 1e6 || gui.threads < 0) {
      std::fprintf(stderr,
                   "sulci: --benchmark-fps and --benchmark-sulci must be 0 to 1e6 seconds, "
                   "--sim-threads >= 0\n");
      return 2;
    }
    return sulci::run_gui(gui);
  };
  app.footer(
      "Exit codes: 0 done; 1 sulci collect found jobs that did not finish; 2 invalid input (a "
      "scenario key, an option, a file that cannot be read "
      "or a folder that cannot be written); 3 stopped by repeated numerical faults (the last good "
      "state is saved); 4 a result file could not be written; 128 + N stopped by signal N after "
      "a final checkpoint (SIGHUP 129, SIGINT 130, SIGQUIT 131, SIGPIPE 141 when the output pipe "
      "closes, SIGTERM 143); 5 an unexpected "
      "error (a bug: the message says where).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the help or the error; its own codes are not ours.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run_parsed();
  } catch (const std::bad_alloc&) {
    // Past the memory check (other programs took memory since): named as
    // too large a problem, like the check's own refusal.
    std::fprintf(stderr,
                 "sulci: out of memory: the problem needs more memory than is available now; "
                 "allowed: a mesh whose estimate (printed at the start of a run) fits in "
                 "MemAvailable\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci: unexpected error: %s\n", e.what());
    return 5;
  }
}
