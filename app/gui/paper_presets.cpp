#include "app/gui/paper_presets.h"

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

namespace sulci {

std::string asset_dir() {
  if (const char* env = std::getenv("SULCI_ASSETS"); env && *env) return env;
  return SULCI_SOURCE_ASSETS;
}

Scenario interactive_scenario() {
  Scenario s;
  s.mesh.nx = s.mesh.ny = 64;
  s.mesh.nz = 17;
  s.perturbation.amplitude = 0.05;
  s.dynamics.gamma = 0.1;
  return s;
}

std::vector<Preset> teaching_presets(const Scenario& quick_start, std::string* error) {
  std::vector<Preset> out;
  out.push_back(
      {"Sulcify (lambda 0.54)",
       "Within about 10 s the flat layer folds into sulci, most of them Y-shaped triple junctions.",
       quick_start});
  const std::string dir = asset_dir() + "/scenarios/paper";
  std::string text;
  if (!read_whole_file(dir + "/index.json", &text)) {
    *error = "no paper presets: cannot read " + dir +
             "/index.json (set SULCI_ASSETS to the assets folder)";
    return out;
  }
  try {
    const auto index = nlohmann::json::parse(text);
    for (const auto& p : index.at("presets")) {
      Preset preset;
      preset.name = p.at("name").get<std::string>();
      preset.watch = p.at("watch").get<std::string>();
      preset.scenario = load_scenario_file(dir + "/" + p.at("file").get<std::string>());
      std::vector<std::string> window;
      if (p.contains("window"))
        for (const auto& [key, value] : p["window"].items())
          window.push_back(key + "=" +
                           (value.is_string() ? value.get<std::string>() : value.dump()));
      apply_overrides(preset.scenario, window);
      out.push_back(std::move(preset));
    }
  } catch (const std::exception& e) {
    *error = "paper presets: " + dir + "/index.json: " + e.what();
  }
  return out;
}

}  // namespace sulci
