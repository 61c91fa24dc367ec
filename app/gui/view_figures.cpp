#include "app/gui/view_figures.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/core/homogeneous_state.h"

namespace sulci {

std::string caption_text(const GuiSnapshot& snap) {
  const Diagnostics& d = snap.diagnostics;
  char stretch[80];
  if (std::abs(d.lambda_x - d.lambda_y) < 5e-4)
    std::snprintf(stretch, sizeof stretch, "lambda %.3f", d.lambda_x);
  else
    std::snprintf(stretch, sizeof stretch, "lambda_x %.3f  lambda_y %.3f", d.lambda_x, d.lambda_y);
  char text[200];
  std::snprintf(text, sizeof text, "step %lld   %s   U/U_ref %.4f   %d I %d Y",
                static_cast<long long>(d.step), stretch,
                d.energy_ref != 0.0 ? d.energy / d.energy_ref : 0.0, d.sulci.I, d.sulci.Y);
  return text;
}

double homogeneous_compressive_stress(const MaterialSpec& material, double lambda_x,
                                      double lambda_y) {
  const NeoHookean m{material.mu, material.K};
  const double lz = vertical_stretch(m, lambda_x, lambda_y);
  const Eigen::Matrix3d sigma =
      m.cauchy_stress(Eigen::Vector3d(lambda_x, lambda_y, lz).asDiagonal());
  return std::max(0.0, -std::min(sigma(0, 0), sigma(1, 1)));
}

void choose_color_range(ColorRangeMode mode, const GuiSnapshot& snap, float manual_lo,
                        float manual_hi, RenderSettings& settings) {
  settings.bar_mark = std::numeric_limits<float>::quiet_NaN();
  settings.bar_mark_label.clear();
  if (mode == ColorRangeMode::kPercentile) {
    settings.auto_range = true;
    return;
  }
  settings.auto_range = false;
  if (mode == ColorRangeMode::kManual) {
    settings.range_lo = manual_lo;
    settings.range_hi = manual_hi > manual_lo ? manual_hi : manual_lo + 1.0f;
    return;
  }
  const Diagnostics& d = snap.diagnostics;
  const MaterialSpec& mat = snap.scenario.material;
  double hi = 1.0, mark = std::nan("");
  const char* label = "";
  switch (settings.field) {
    case SurfaceField::kCompressiveStress:
      mark = homogeneous_compressive_stress(mat, d.lambda_x, d.lambda_y);
      hi = kPhysicalRangeMultiple * mark;
      label = "flat";
      break;
    case SurfaceField::kEnergyDensity:
      mark = homogeneous_energy_density(NeoHookean{mat.mu, mat.K}, d.lambda_x, d.lambda_y);
      hi = kPhysicalRangeMultiple * mark;
      label = "flat";
      break;
    case SurfaceField::kHeight: {
      const double h = std::max(1e-6, double(snap.surface.mean_height));
      settings.range_lo = float(-kHeightRangeFraction * h);
      settings.range_hi = float(kHeightRangeFraction * h);
      settings.bar_mark = 0.0f;
      settings.bar_mark_label = "flat";
      return;
    }
    case SurfaceField::kContact:
      break;
  }
  // At lambda = 1 the homogeneous state is stress free: keep a span.
  if (!(hi > 1e-6)) hi = 1e-6 + (std::isfinite(mark) ? mark : 0.0);
  settings.range_lo = 0.0f;
  settings.range_hi = float(hi);
  if (std::isfinite(mark) && mark > 0.0) {
    settings.bar_mark = float(mark);
    settings.bar_mark_label = label;
  }
}

OrbitCamera fit_layer(OrbitCamera camera, float w, float d, float z, float aspect,
                      const ViewMargins& m) {
  // The free part of the view in normalised device coordinates.
  const float fx0 = -1.0f + 2.0f * m.left, fx1 = 1.0f - 2.0f * m.right;
  const float fy0 = -1.0f + 2.0f * m.bottom, fy1 = 1.0f - 2.0f * m.top;
  // The box corners' extent on screen, from this camera.
  auto extent = [&](const OrbitCamera& c, float* x0, float* x1, float* y0, float* y1) {
    const Eigen::Matrix4f vp = c.projection(aspect) * c.view();
    *x0 = *y0 = 1e9f;
    *x1 = *y1 = -1e9f;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector4f q =
          vp * Eigen::Vector4f(k & 1 ? w : 0.0f, k & 2 ? d : 0.0f, k & 4 ? z : 0.0f, 1.0f);
      if (q.w() <= 1e-6f) return false;
      *x0 = std::min(*x0, q.x() / q.w());
      *x1 = std::max(*x1, q.x() / q.w());
      *y0 = std::min(*y0, q.y() / q.w());
      *y1 = std::max(*y1, q.y() / q.w());
    }
    return true;
  };
  auto fits = [&](float distance) {
    OrbitCamera c = camera;
    c.distance = distance;
    float x0, x1, y0, y1;
    return extent(c, &x0, &x1, &y0, &y1) && x1 - x0 <= fx1 - fx0 && y1 - y0 <= fy1 - fy0;
  };
  // Size by bisection on the distance, then slide the target sideways so the
  // layer sits in the middle of the free part; twice, as sliding changes the
  // perspective a little.
  for (int pass = 0; pass < 3; ++pass) {
    float near = 1e-3f * camera.distance, far = camera.distance;
    while (!fits(far) && far < 1e6f) far *= 2.0f;
    for (int it = 0; it < 40; ++it) {
      const float mid = 0.5f * (near + far);
      (fits(mid) ? far : near) = mid;
    }
    camera.distance = far;
    float x0, x1, y0, y1;
    if (!extent(camera, &x0, &x1, &y0, &y1)) break;
    const Eigen::Matrix4f view = camera.view(), proj = camera.projection(aspect);
    // Moving the target by one unit along the screen's right (up) axis moves
    // points at the target's depth by proj(0,0) / distance (proj(1,1) / distance).
    const float dx = 0.5f * (x0 + x1) - 0.5f * (fx0 + fx1),
                dy = 0.5f * (y0 + y1) - 0.5f * (fy0 + fy1);
    const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(),
                          up = view.block<1, 3>(1, 0).transpose();
    camera.target +=
        right * (dx * camera.distance / proj(0, 0)) + up * (dy * camera.distance / proj(1, 1));
  }
  return camera;
}

}  // namespace sulci
