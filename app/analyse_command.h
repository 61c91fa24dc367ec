#pragma once
/// @file analyse_command.h
/// `sulci analyse STATE.ckpt --out DIR`: a saved state's figures —
/// analysis.json (sulcus counts, dominant spacing in h, U/U_ref),
/// profile.csv (the surface along a line, Fig. 2a, b), energy_map.csv and
/// energy_map.png (depth-averaged energy density in material coordinates,
/// Fig. 3a, b), energy_depth.csv (energy density against depth, Fig. 3c) and
/// skeleton.png (the sulci's skeleton, junctions coloured by kind; their
/// morphology is in analysis.json).

#include <string>

namespace sulci {

struct AnalyseOptions {
  std::string checkpoint;
  std::string out_dir;
  double profile_y = -1.0;  ///< reference y of the profile line in units of h (< 0: mid-box)
  int map_scale = 4;        ///< PNG pixels per column cell
  bool force = false;
};

/// Returns 0 written, 2 bad input or an unwritable folder.
int analyse_command(const AnalyseOptions& options);

}  // namespace sulci
