#pragma once
/// @file sweep_spec.h
/// A parameter sweep: a base scenario, keys set once, and keys varied over
/// lists of values, expanded into the Cartesian product of independent
/// scenarios (jobs). A spec file is JSON:
///
///     {"base": "fig5.json",                   // optional, relative to the spec
///      "set":  {"run.steps": 20000},           // optional
///      "vary": {"material.K": [2, 5, 30],
///               "load.lambda_x,load.lambda_y": [0.54, 0.6]}}
///
/// A varied name holding several keys joined by commas sets all of them to
/// each value (isotropic stretch). Jobs are numbered in order, the last
/// varied name changing fastest.

#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sulci {

struct SweepJob {
  std::string name;                 ///< "job_0001", ...
  std::vector<std::string> values;  ///< one per varied name, as written in the spec
  Scenario scenario;
};

struct SweepPlan {
  std::vector<std::string> varied;  ///< the varied names, in spec order
  std::vector<SweepJob> jobs;
};

/// The most jobs one spec may expand into.
inline constexpr std::size_t kMaxSweepJobs = 100000;

/// Expand a spec's JSON text; `origin` names it in errors and `base_dir`
/// resolves a relative "base". Throws ScenarioError naming the offending
/// key or value.
SweepPlan expand_sweep(const std::string& json_text, const std::string& origin,
                       const std::string& base_dir);

}  // namespace sulci
