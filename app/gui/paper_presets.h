#pragma once
/// @file paper_presets.h
/// The window's one-click presets: a quick start, then every experiment of
/// the paper from assets/scenarios/paper/index.json (each scenario file with
/// the overrides that make it interactive) and the line saying what to
/// watch for.

#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sulci {

struct Preset {
  std::string name;
  std::string watch;
  Scenario scenario;
};

/// The assets folder: $SULCI_ASSETS, else the source tree's assets/.
std::string asset_dir();

/// The quick start followed by the paper's presets. A missing or broken
/// index leaves only the quick start and says why in *error.
std::vector<Preset> teaching_presets(const Scenario& quick_start, std::string* error);

}  // namespace sulci
