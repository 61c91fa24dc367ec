#pragma once
/// @file view_figures.h
/// What the window's 3-D view shows besides the surface: the caption, the
/// colour range with a physical meaning, and a camera that frames the layer.

#include <string>

#include "app/gui/sim_worker.h"
#include "render/orbit_camera.h"
#include "render/surface_renderer.h"

namespace sulci {

/// The caption: step, lambda (lambda_x and lambda_y when they differ),
/// U/U_ref and the I and Y counts. ASCII: the renderer's font has no Greek.
std::string caption_text(const GuiSnapshot& snap);

/// How the colour bar's range is chosen.
enum class ColorRangeMode {
  /// Fixed by the homogeneous state, the same in every frame: stress and
  /// energy density from 0 to kPhysicalRangeMultiple times the homogeneous
  /// state's value at the current stretch (marked on the bar), height
  /// +-kHeightRangeFraction of the layer's thickness, contact 0 to 1.
  kPhysical,
  kPercentile,  ///< the 2nd to the 98th percentile of the field on the surface
  kManual,      ///< the user's low and high
};

/// The physical range spans 0 to this multiple of the homogeneous value:
/// relieved regions read dark, the homogeneous state sits mid-bar, and
/// concentrations up to twice the homogeneous stress stay distinguishable.
inline constexpr double kPhysicalRangeMultiple = 2.0;
inline constexpr double kHeightRangeFraction = 0.25;

/// The homogeneous state's largest compressive principal Cauchy stress
/// (positive = compression) at these stretches and material.
double homogeneous_compressive_stress(const MaterialSpec& material, double lambda_x,
                                      double lambda_y);

/// Set `settings`' range (and bar mark) for `mode` from the snapshot.
void choose_color_range(ColorRangeMode mode, const GuiSnapshot& snap, float manual_lo,
                        float manual_hi, RenderSettings& settings);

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
