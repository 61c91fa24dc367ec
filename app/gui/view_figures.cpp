#include "app/gui/view_figures.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sulci {

void choose_color_range(ColorRangeMode mode, float manual_lo, float manual_hi,
                        RenderSettings& settings) {
  settings.bar_mark = std::numeric_limits<float>::quiet_NaN();
  settings.bar_mark_label.clear();
  settings.physical_range = mode == ColorRangeMode::kPhysical;
  settings.auto_range = mode == ColorRangeMode::kPercentile;
  if (mode == ColorRangeMode::kManual) {
    settings.range_lo = manual_lo;
    settings.range_hi = manual_hi > manual_lo ? manual_hi : manual_lo + 1.0f;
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
