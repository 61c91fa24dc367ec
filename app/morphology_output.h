#pragma once
/// @file morphology_output.h
/// What `sulci analyse` writes of a pattern's morphology
/// (sim/analysis/sulcus_morphology.h): its JSON object and the top view of
/// the skeleton with each junction coloured by its kind.

#include <string>

#include "common/png_image.h"
#include "sim/analysis/sulcus_morphology.h"

namespace sulci {

/// The "morphology" object of analysis.json; distances in units of h (`h` is
/// the length of h in the units of the morphology's cells).
std::string morphology_json(const SulcusMorphology& m, double h);

/// The raster top down with y up, `scale` pixels per cell: the sulcus mask
/// dark grey, the skeleton white, junction cells green (Y), orange (T), red
/// (crossing) or magenta (other).
RgbaImage skeleton_image(const std::vector<std::uint8_t>& mask, const SulcusAnalysis& a,
                         const SulcusMorphology& m, int nx, int ny, int scale);

}  // namespace sulci
