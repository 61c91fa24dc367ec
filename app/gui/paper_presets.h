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

/// The scenario the window opens with: a 4h x 4h box at h = 16 a, fine
/// enough through the thickness for the paper's Y's at 0.54 (at h = 8 a the
/// same stretch grows mostly I's), from noise of 0.05 a under a tenth of the
/// paper's damping, so that it sulcifies within seconds. The damping sets
/// the path, not the minima.
Scenario interactive_scenario();

/// The quick start followed by the paper's presets. A missing or broken
/// index leaves only the quick start and says why in *error.
std::vector<Preset> teaching_presets(const Scenario& quick_start, std::string* error);

}  // namespace sulci
