#include "render/view_annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sulci {

std::string caption_text(const SurfaceSnapshot& s) {
  char stretch[80];
  if (std::abs(s.lambda_x - s.lambda_y) < 5e-4)
    std::snprintf(stretch, sizeof stretch, "lambda %.3f", s.lambda_x);
  else
    std::snprintf(stretch, sizeof stretch, "lambda_x %.3f  lambda_y %.3f", s.lambda_x, s.lambda_y);
  char counts[64] = "";
  if (s.sulci_I >= 0 && s.sulci_Y >= 0)
    std::snprintf(counts, sizeof counts, "   %d I %d Y", s.sulci_I, s.sulci_Y);
  char text[220];
  std::snprintf(text, sizeof text, "step %lld   %s   U/U_ref %.4f%s",
                static_cast<long long>(s.step), stretch, s.energy_ratio, counts);
  return text;
}

PhysicalRange physical_range(const SurfaceSnapshot& s, SurfaceField field) {
  PhysicalRange r;
  r.mark = std::numeric_limits<float>::quiet_NaN();
  double flat = 0.0;
  switch (field) {
    case SurfaceField::kCompressiveStress:
      flat = s.flat_stress;
      break;
    case SurfaceField::kEnergyDensity:
      flat = s.flat_energy_density;
      break;
    case SurfaceField::kHeight: {
      const double h = std::max(1e-6, double(s.mean_height));
      r.lo = float(-kHeightRangeFraction * h);
      r.hi = float(kHeightRangeFraction * h);
      r.mark = 0.0f;
      r.label = "flat";
      return r;
    }
    case SurfaceField::kContact:
      return r;
  }
  // At lambda = 1 the homogeneous state is stress free: keep a span.
  r.lo = 0.0f;
  r.hi = float(std::max(kPhysicalRangeMultiple * flat, 1e-6 + flat));
  if (flat > 0.0) {
    r.mark = float(flat);
    r.label = "flat";
  }
  return r;
}

}  // namespace sulci
