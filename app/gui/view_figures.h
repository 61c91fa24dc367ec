#pragma once
/// @file view_figures.h
/// The window's choice of colour range, and a camera that frames the layer
/// in the part of the view the panel leaves free.

#include "render/orbit_camera.h"
#include "render/surface_renderer.h"

namespace sulci {

/// How the colour bar's range is chosen.
enum class ColorRangeMode {
  /// Fixed by the homogeneous state, the same in every frame
  /// (physical_range() in render/view_annotations.h).
  kPhysical,
  kPercentile,  ///< the 2nd to the 98th percentile of the field on the surface
  kManual,      ///< the user's low and high
};

/// Set `settings`' range for `mode` (the manual one from manual_lo, manual_hi).
void choose_color_range(ColorRangeMode mode, float manual_lo, float manual_hi,
                        RenderSettings& settings);

/// Fractions of a view's width (left, right) and height (bottom, top) kept
/// free of the layer: the colour bar, the caption.
struct ViewMargins {
  float left = 0.03f, right = 0.03f, bottom = 0.03f, top = 0.03f;
};

/// `camera` moved along its line of sight, and its target sideways, until
/// the whole layer (lateral size w x d, thickness z, base at z = 0) fills the
/// free part of a view of this aspect.
OrbitCamera fit_layer(OrbitCamera camera, float w, float d, float z, float aspect,
                      const ViewMargins& margins);

}  // namespace sulci
