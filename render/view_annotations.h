#pragma once
/// @file view_annotations.h
/// What a view of the layer shows besides the surface, the same in the
/// window, in `sulci render` and in recorded frames: the caption and the
/// colour range with a physical meaning.

#include <string>

#include "common/surface_snapshot.h"

namespace sulci {

/// The caption: step, lambda (lambda_x and lambda_y when they differ),
/// U/U_ref and, where counted, the I and Y counts. ASCII: the renderer's font
/// has no Greek.
std::string caption_text(const SurfaceSnapshot& snapshot);

/// The physical range spans 0 to this multiple of the homogeneous value:
/// relieved regions read dark, the homogeneous state sits mid-bar, and
/// concentrations up to twice the homogeneous stress stay distinguishable.
inline constexpr double kPhysicalRangeMultiple = 2.0;
/// The height range: this fraction of the layer's thickness either side of flat.
inline constexpr double kHeightRangeFraction = 0.25;

/// A colour range fixed by the homogeneous state, so that every frame reads
/// the same: stress and energy density from 0 to kPhysicalRangeMultiple times
/// the homogeneous state's value at the snapshot's stretch (marked "flat"),
/// height +-kHeightRangeFraction of the layer's thickness (0 marked "flat"),
/// contact 0 to 1 (no mark).
struct PhysicalRange {
  float lo = 0.0f, hi = 1.0f;
  float mark = 0.0f;  ///< NaN: none
  const char* label = "";
};
PhysicalRange physical_range(const SurfaceSnapshot& snapshot, SurfaceField field);

}  // namespace sulci
