#include "app/sweep_command.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "app/output_folder.h"
#include "common/atomic_file.h"
#include "sim/io/energy_log.h"
#include "sim/protocol/protocol_runner.h"
#include "sim/protocol/sweep_spec.h"
#include "sim/scenario/scenario.h"

namespace sulci {

namespace {

// A word for the shell that stands for exactly `s`, whatever it holds
// (spaces, quotes, $, backquotes): single-quoted, each ' written as '\''.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// Whether a job's folder is the one its sweep.csv row describes: its
// scenario holds the row's values, and the run's copy of the scenario (when
// it ran) is that scenario, up to run.steps (a resume may raise it).
bool job_matches(const std::string& job_dir, const std::vector<std::string>& varied,
                 const std::vector<std::string>& cells, std::string* why) {
  std::string text;
  Scenario job;
  try {
    if (!read_whole_file(job_dir + "/scenario.json", &text)) {
      *why = job_dir + "/scenario.json cannot be read";
      return false;
    }
    job = parse_scenario(text, job_dir + "/scenario.json");
    for (std::size_t c = 1; c < varied.size(); ++c) {
      std::size_t start = 0;
      while (start <= varied[c].size()) {
        // Keys varied together are listed as "a;b" (cell() turns commas).
        const std::size_t comma = std::min(varied[c].find(';', start), varied[c].size());
        const std::string key = varied[c].substr(start, comma - start);
        Scenario as_listed = job;
        assign_override(as_listed, key + "=" + cells[c]);
        if (to_json(as_listed) != to_json(job)) {
          *why = "sweep.csv lists " + key + " = " + cells[c] + ", its scenario.json holds another";
          return false;
        }
        start = comma + 1;
      }
    }
    // Results without the scenario that made them cannot be tied to the job.
    const bool has_results = std::filesystem::exists(job_dir + "/out/energy.csv") ||
                             std::filesystem::exists(job_dir + "/out/protocol.csv");
    if (has_results && !read_whole_file(job_dir + "/out/scenario.json", &text)) {
      *why = "out/ holds results but no readable out/scenario.json to tie them to the job";
      return false;
    }
    if (has_results) {
      Scenario ran = parse_scenario(text, job_dir + "/out/scenario.json");
      ran.run.steps = job.run.steps;
      if (to_json(ran) != to_json(job)) {
        *why = "out/ holds the results of another scenario than the job's";
        return false;
      }
    }
  } catch (const ScenarioError& e) {
    *why = e.what();
    return false;
  }
  return true;
}

}  // namespace

namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

// A value as one CSV cell: a list value's commas would split it.
std::string cell(std::string v) {
  for (char& c : v)
    if (c == ',') c = ';';
  return v;
}

}  // namespace

int sweep_command(const SweepOptions& o) {
  const char* who = "sulci sweep";
  if (o.threads_per_job < 1 || o.threads_per_job > 1024) {
    std::fprintf(stderr, "%s: --threads-per-job = %d is invalid: allowed 1 to 1024\n", who,
                 o.threads_per_job);
    return 2;
  }
  SweepPlan plan;
  try {
    std::string text;
    if (!read_whole_file(o.spec_path, &text))
      throw ScenarioError("cannot open sweep spec \"" + o.spec_path + "\"");
    const std::string base_dir = fs::path(o.spec_path).parent_path().string();
    plan = expand_sweep(text, o.spec_path, base_dir.empty() ? "." : base_dir);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  // jobs.txt holds one job per line: a path with a line break (or another
  // control character) would split a job in two.
  std::error_code absolute_ec;
  for (const unsigned char ch : fs::absolute(o.out_dir, absolute_ec).string())
    if (ch < 0x20 || ch == 0x7f) {
      std::fprintf(stderr,
                   "%s: --out holds a control character (a line break or tab); jobs.txt has "
                   "one job per line, so allowed are paths without them\n",
                   who);
      return 2;
    }
  try {
    prepare_output_folder(o.out_dir, o.force,
                          {{"jobs.txt", "slurm.sbatch", "sweep.csv"}, {"jobs"}, false});
    const std::string dir = fs::canonical(o.out_dir).string();
    std::error_code ec;
    const std::string exe = fs::canonical("/proc/self/exe", ec).string();
    std::string jobs, table = "job";
    for (const auto& v : plan.varied) {
      table += ',';
      table += cell(v);
    }
    table += "\n";
    for (const SweepJob& j : plan.jobs) {
      const std::string jd = dir + "/jobs/" + j.name;
      fs::create_directories(jd, ec);
      if (ec) throw OutputError("cannot create " + jd + ": " + ec.message());
      write_file_atomically(jd + "/scenario.json", to_json(j.scenario));
      // $SULCI overrides the executable, e.g. on other machines of a cluster.
      std::ostringstream line;
      line << "s=${SULCI:-" << shell_quote(exe) << "}; \"$s\" run "
           << shell_quote(jd + "/scenario.json") << " --out " << shell_quote(jd + "/out")
           << " --force --quiet --threads " << o.threads_per_job << " > "
           << shell_quote(jd + "/log.txt") << " 2>&1\n";
      jobs += line.str();
      table += j.name;
      for (const auto& v : j.values) {
        table += ',';
        table += cell(v);
      }
      table += "\n";
    }
    write_file_atomically(dir + "/jobs.txt", jobs);
    write_file_atomically(dir + "/sweep.csv", table);
    std::ostringstream slurm;
    slurm << "#!/bin/bash\n#SBATCH --job-name=sulci-sweep\n#SBATCH --array=1-" << plan.jobs.size()
          << "\n#SBATCH --cpus-per-task=" << o.threads_per_job
          << "\n# One line of jobs.txt per array task.\n"
          << "sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shell_quote(dir + "/jobs.txt") << " | bash\n";
    write_file_atomically(dir + "/slurm.sbatch", slurm.str());
    // The commands as words a shell takes back exactly, to copy and paste.
    const std::string jobs_txt = shell_quote(dir + "/jobs.txt"),
                      sbatch = shell_quote(dir + "/slurm.sbatch"), folder = shell_quote(dir),
                      results = shell_quote(dir + "/results.csv");
    std::fprintf(stderr,
                 "%s: %zu jobs in %s/jobs/\n  run them:   parallel -j %d < %s   (or sbatch %s)\n"
                 "  then:       sulci collect %s --out %s\n",
                 who, plan.jobs.size(), dir.c_str(), 2, jobs_txt.c_str(), sbatch.c_str(),
                 folder.c_str(), results.c_str());
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  return 0;
}

int collect_command(const CollectOptions& o) {
  const char* who = "sulci collect";
  std::string text;
  if (!read_whole_file(o.dir + "/sweep.csv", &text)) {
    std::fprintf(stderr,
                 "%s: %s/sweep.csv cannot be read: is %s a folder written by sulci sweep?\n", who,
                 o.dir.c_str(), o.dir.c_str());
    return 2;
  }
  const auto plan = lines_of(text);
  if (plan.empty() || plan[0].rfind("job", 0) != 0) {
    std::fprintf(stderr, "%s: %s/sweep.csv is not a sweep table\n", who, o.dir.c_str());
    return 2;
  }
  // The table goes beside the sweep, never over its files or its jobs'
  // results, and replaces only an earlier table of collect's.
  try {
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(o.out, ec);
    const fs::path sweep = fs::weakly_canonical(fs::path(o.dir), ec);
    const std::string within = fs::relative(target, sweep, ec).string();
    for (const char* own : {"sweep.csv", "jobs.txt", "slurm.sbatch"})
      if (within == own)
        throw OutputError("--out " + o.out + " is the sweep's own " + own + "; it is not replaced");
    if (within == "jobs" || within.rfind("jobs/", 0) == 0)
      throw OutputError("--out " + o.out +
                        " lies in the sweep's jobs/ folder, among its results; write elsewhere");
    check_replaceable(o.out, "job,", "a table written by sulci collect");
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  const auto varied = cells_of(plan[0]);
  const std::string file = o.stages ? "protocol.csv" : "energy.csv";
  std::string header, out;
  int unfinished = 0;
  for (std::size_t r = 1; r < plan.size(); ++r) {
    const auto cells = cells_of(plan[r]);
    const std::string job = cells.at(0);
    // Names as sweep writes them: a table edited to name other paths is refused.
    if (job.size() < 5 || job.compare(0, 4, "job_") != 0 ||
        job.find_first_not_of("0123456789", 4) != std::string::npos ||
        cells.size() != varied.size()) {
      std::fprintf(stderr, "%s: %s/sweep.csv line %zu is not a row sweep writes\n", who,
                   o.dir.c_str(), r + 1);
      return 2;
    }
    const std::string out_dir = o.dir + "/jobs/" + job + "/out/";
    std::string mismatch;
    if (!job_matches(o.dir + "/jobs/" + job, varied, cells, &mismatch)) {
      std::fprintf(stderr, "%s: %s: %s\n", who, job.c_str(), mismatch.c_str());
      ++unfinished;
      out += plan[r] + ",mismatched\n";
      continue;
    }
    std::string results, status = "missing";
    const bool found = read_whole_file(out_dir + file, &results);
    auto rows = found ? lines_of(results) : std::vector<std::string>{};
    // Only rows as a run writes them (finite numbers, steps rising) are results.
    StepTable table(o.stages ? ProtocolRunner::csv_header() : EnergyLog::header());
    std::string why;
    const bool sound = !found || table.parse(results, INT64_MAX, &why);
    // The job's own word for how it ended (written by sulci run).
    std::string said;
    if (rows.size() >= 2 || (o.stages && !found && fs::exists(out_dir + "energy.csv"))) {
      const auto words = read_whole_file(out_dir + "status.txt", &said)
                             ? lines_of(said)
                             : std::vector<std::string>{};
      status = "unknown";
      for (const char* known : {"finished", "fault", "interrupted", "unwritten"})
        if (!words.empty() && words[0] == known) status = known;
      if (!words.empty() && words[0] == "running") status = "running-or-killed";
    }
    if (!sound) {
      status = "unreadable";
      rows.clear();
      std::fprintf(stderr, "%s: %s%s %s\n", who, out_dir.c_str(), file.c_str(), why.c_str());
    }
    if (status != "finished") ++unfinished;
    if (rows.size() < 2) {
      out += plan[r] + "," + status + "\n";
      continue;
    }
    if (header.empty()) header = plan[0] + ",status," + rows[0];
    if (o.stages)
      for (std::size_t k = 1; k < rows.size(); ++k)
        out += plan[r] + "," + status + "," + rows[k] + "\n";
    else
      out += plan[r] + "," + status + "," + rows.back() + "\n";
  }
  if (header.empty()) header = plan[0] + ",status";
  try {
    write_file_atomically(o.out, header + "\n" + out);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  std::fprintf(stderr,
               "%s: %zu jobs, %d not finished (missing, stopped or interrupted); table in %s\n",
               who, plan.size() - 1, unfinished, o.out.c_str());
  return unfinished ? 1 : 0;
}

}  // namespace sulci
