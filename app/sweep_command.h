#pragma once
/// @file sweep_command.h
/// `sulci sweep SPEC --out DIR`: a sweep spec (sim/protocol/sweep_spec.h) expanded
/// into DIR/jobs/job_NNNN/scenario.json, a job list DIR/jobs.txt with one
/// shell command per line (for GNU parallel: `parallel -j 2 < DIR/jobs.txt`),
/// a Slurm array script DIR/slurm.sbatch running the same lines, and
/// DIR/sweep.csv naming each job's varied values.
/// `sulci collect DIR --out TABLE.csv`: each job's final energy.csv row (or
/// every protocol.csv row with --stages) beside its varied values.

#include <string>

namespace sulci {

struct SweepOptions {
  std::string spec_path;
  std::string out_dir;
  int threads_per_job = 1;  ///< --threads given to each job's sulci run
  bool force = false;
};

/// Returns the exit code: 0 written, 2 bad spec or unwritable folder.
int sweep_command(const SweepOptions& options);

struct CollectOptions {
  std::string dir;
  std::string out;
  bool stages = false;  ///< every protocol.csv row instead of the final energy.csv row
};

/// Returns 0 when every job had results, 1 when some were missing (their
/// rows say "missing"), 2 when DIR is not a sweep or TABLE cannot be written.
int collect_command(const CollectOptions& options);

}  // namespace sulci
