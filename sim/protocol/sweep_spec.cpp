#include "sim/protocol/sweep_spec.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/protocol/protocol_runner.h"
#include "sim/scenario/strict_json.h"

namespace sulci {

namespace {

using nlohmann::ordered_json;

// The text --set would take for a JSON value.
std::string assignment_text(const ordered_json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::vector<std::string> split_keys(const std::string& name) {
  std::vector<std::string> keys;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = name.find(',', start);
    keys.push_back(
        name.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return keys;
}

}  // namespace

SweepPlan expand_sweep(const std::string& json_text, const std::string& origin,
                       const std::string& base_dir) {
  ordered_json root;
  try {
    root = parse_json_without_repeated_keys<ordered_json>(json_text, origin);
  } catch (const ordered_json::exception& e) {
    throw ScenarioError(origin + " is not valid JSON: " + e.what());
  }
  if (!root.is_object())
    throw ScenarioError(origin + ": a sweep spec is a JSON object with \"vary\"");
  for (auto& [k, v] : root.items())
    if (k != "base" && k != "set" && k != "vary")
      throw ScenarioError(origin + ": unknown entry \"" + k + "\"; allowed: base, set, vary");

  Scenario base;
  if (root.contains("base")) {
    if (!root["base"].is_string())
      throw ScenarioError(origin + ": \"base\" must be a scenario file name");
    const std::string path = root["base"].get<std::string>();
    base = load_scenario_file(!path.empty() && path[0] == '/' ? path : base_dir + "/" + path);
  }
  auto apply = [&](Scenario& s, const std::string& key, const ordered_json& v) {
    try {
      // Typed as in a scenario file: "60" is not the number 60.
      assign_json_value(s, key, v.dump());
    } catch (const ScenarioError& e) {
      throw ScenarioError(origin + ": " + e.what());
    }
  };
  if (root.contains("set")) {
    if (!root["set"].is_object())
      throw ScenarioError(origin + ": \"set\" must be an object of section.key: value");
    for (auto& [k, v] : root["set"].items()) apply(base, k, v);
  }
  // Each job is validated once, whole, after its values are set.
  auto check = [&](const Scenario& s, const std::string& what) {
    try {
      validate(s);
    } catch (const ScenarioError& e) {
      throw ScenarioError(origin + ": " + what + ": " + e.what());
    }
  };
  if (!root.contains("vary") || !root["vary"].is_object() || root["vary"].empty())
    throw ScenarioError(
        origin + ": \"vary\" must be an object of section.key: [values] with at least one key");

  SweepPlan plan;
  std::vector<std::vector<std::string>> keys;
  std::vector<std::vector<ordered_json>> values;
  std::size_t total = 1;
  for (auto& [name, list] : root["vary"].items()) {
    if (!list.is_array() || list.empty())
      throw ScenarioError(origin + ": vary \"" + name + "\" must be a non-empty list of values");
    plan.varied.push_back(name);
    keys.push_back(split_keys(name));
    // A key named twice in one entry, or both set and varied, is ambiguous.
    for (std::size_t a = 0; a < keys.back().size(); ++a) {
      const std::string& k = keys.back()[a];
      if (std::find(keys.back().begin() + std::ptrdiff_t(a) + 1, keys.back().end(), k) !=
          keys.back().end())
        throw ScenarioError(origin + ": \"" + k + "\" is named twice in vary \"" + name +
                            "\"; allowed: each key once");
      if (root.contains("set") && root["set"].contains(k))
        throw ScenarioError(origin + ": \"" + k +
                            "\" is both in \"set\" and varied; allowed: one of the two");
    }
    // A key varied by two entries would take two values at once.
    for (std::size_t d = 0; d + 1 < keys.size(); ++d)
      for (const auto& k : keys.back())
        if (std::find(keys[d].begin(), keys[d].end(), k) != keys[d].end())
          throw ScenarioError(origin + ": \"" + k +
                              "\" is varied twice; allowed: each key in one "
                              "entry of \"vary\"");
    values.emplace_back(list.begin(), list.end());
    // The same value twice would make two identical jobs.
    for (std::size_t a = 0; a < values.back().size(); ++a)
      for (std::size_t b = a + 1; b < values.back().size(); ++b)
        if (values.back()[a] == values.back()[b] ||
            (values.back()[a].is_number() && values.back()[b].is_number() &&
             values.back()[a].get<double>() == values.back()[b].get<double>()))
          throw ScenarioError(origin + ": vary \"" + name + "\" lists " + values.back()[a].dump() +
                              " twice; allowed: each value once");
    total *= list.size();
    if (total > kMaxSweepJobs)
      throw ScenarioError(origin + ": the sweep expands into more than " +
                          std::to_string(kMaxSweepJobs) + " jobs; allowed: at most " +
                          std::to_string(kMaxSweepJobs));
  }
  // Mixed-radix count over the lists, the last one fastest.
  for (std::size_t j = 0; j < total; ++j) {
    SweepJob job;
    char name[32];
    std::snprintf(name, sizeof name, "job_%04zu", j + 1);
    job.name = name;
    job.scenario = base;
    std::size_t rest = j, stride = total;
    for (std::size_t d = 0; d < values.size(); ++d) {
      stride /= values[d].size();
      const ordered_json& v = values[d][rest / stride];
      rest %= stride;
      for (const auto& k : keys[d]) apply(job.scenario, k, v);
      job.values.push_back(assignment_text(v));
    }
    check(job.scenario, job.name);
    // The protocol's stages too, as sulci run would build them.
    try {
      protocol_stages(job.scenario);
    } catch (const ScenarioError& e) {
      throw ScenarioError(origin + ": " + job.name + ": " + e.what());
    }
    plan.jobs.push_back(std::move(job));
  }
  return plan;
}

}  // namespace sulci
