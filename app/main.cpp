// sulci: the headless command line of the surface-sulci simulator.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/run_command.h"
#include "sim/scenario.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Sulci: simulates surface sulci, the cusped folds of a soft elastic layer squeezed sideways\n"
      "(Tallinen, Biggins & Mahadevan, PRL 2013)."};
  app.require_subcommand(1);

  sulci::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "Run a scenario headless; writes energy.csv, scenario.json and state.ckpt to --out");
  run_cmd->add_option("scenario", run.scenario_path, "Scenario file (JSON)")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (must be new or empty unless --force)")
      ->required();
  run_cmd->add_option("--set", run.overrides, "Override a scenario key: section.key=value (repeatable)");
  run_cmd->add_option("--threads", run.threads, "Worker threads (default: all cores)");
  run_cmd->add_flag("--force", run.force, "Write into an output folder that already holds files");
  run_cmd->add_flag("--quiet", run.quiet, "No progress output");
  run_cmd->footer("Scenario keys (JSON sections and --set names):\n" + sulci::scenario_key_help());

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (run_cmd->parsed()) return sulci::run_command(run);
  return 0;
}
