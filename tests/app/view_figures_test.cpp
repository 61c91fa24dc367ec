#include "app/gui/view_figures.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace sulci {
namespace {

TEST(ViewFigures, HomogeneousStressIsTheFlatLayersStress) {
  const MaterialSpec rubber;  // mu 1, K 30
  // The flat 64 x 64 x 9 layer's surface stress at 0.54 reads 10.549 in the window.
  EXPECT_NEAR(homogeneous_compressive_stress(rubber, 0.54, 0.54), 10.549, 0.01);
  EXPECT_NEAR(homogeneous_compressive_stress(rubber, 1.0, 1.0), 0.0, 1e-9);
  // More squeezed, more stress; the larger of the two lateral compressions counts.
  EXPECT_GT(homogeneous_compressive_stress(rubber, 0.5, 0.5),
            homogeneous_compressive_stress(rubber, 0.6, 0.6));
  EXPECT_GT(homogeneous_compressive_stress(rubber, 0.6, 1.0), 0.0);
}

TEST(ViewFigures, PhysicalRangeIsTwiceTheFlatStressAndMarksIt) {
  GuiSnapshot snap;
  snap.diagnostics.lambda_x = snap.diagnostics.lambda_y = 0.6;
  RenderSettings s;
  choose_color_range(ColorRangeMode::kPhysical, snap, 0, 1, s);
  const double flat = homogeneous_compressive_stress(snap.scenario.material, 0.6, 0.6);
  EXPECT_FALSE(s.auto_range);
  EXPECT_FLOAT_EQ(s.range_lo, 0.0f);
  EXPECT_NEAR(s.range_hi, kPhysicalRangeMultiple * flat, 1e-4);
  EXPECT_NEAR(s.bar_mark, flat, 1e-4);
  choose_color_range(ColorRangeMode::kPercentile, snap, 0, 1, s);
  EXPECT_TRUE(s.auto_range);
  EXPECT_FALSE(std::isfinite(s.bar_mark));
  // Uncompressed, the flat state is stress free: the range keeps a span.
  snap.diagnostics.lambda_x = snap.diagnostics.lambda_y = 1.0;
  choose_color_range(ColorRangeMode::kPhysical, snap, 0, 1, s);
  EXPECT_GT(s.range_hi, s.range_lo);
}

TEST(ViewFigures, CaptionNamesBothStretchesOnlyWhenTheyDiffer) {
  GuiSnapshot snap;
  snap.diagnostics.step = 1200;
  snap.diagnostics.lambda_x = snap.diagnostics.lambda_y = 0.54;
  snap.diagnostics.energy = 0.97;
  snap.diagnostics.energy_ref = 1.0;
  snap.diagnostics.sulci.I = 10;
  snap.diagnostics.sulci.Y = 2;
  EXPECT_EQ(caption_text(snap), "step 1200   lambda 0.540   U/U_ref 0.9700   10 I 2 Y");
  snap.diagnostics.lambda_y = 1.0;
  EXPECT_EQ(caption_text(snap),
            "step 1200   lambda_x 0.540  lambda_y 1.000   U/U_ref 0.9700   10 I 2 Y");
}

// Every corner of the layer inside the free part of the view, and the layer
// as large as it can be there (one side touching).
TEST(ViewFigures, TheCameraFramesTheWholeLayerInTheFreePart) {
  for (CameraPreset preset : {CameraPreset::kOblique, CameraPreset::kTop}) {
    const float w = 64, d = 64, z = 9, aspect = 875.0f / 800.0f;
    ViewMargins m;
    m.right = 0.35f;
    m.top = 0.07f;
    const OrbitCamera c = fit_layer(OrbitCamera::framing(preset, w, d, z), w, d, z, aspect, m);
    const Eigen::Matrix4f vp = c.projection(aspect) * c.view();
    float x0 = 9, x1 = -9, y0 = 9, y1 = -9;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector4f q =
          vp * Eigen::Vector4f(k & 1 ? w : 0.0f, k & 2 ? d : 0.0f, k & 4 ? z : 0.0f, 1.0f);
      x0 = std::min(x0, q.x() / q.w());
      x1 = std::max(x1, q.x() / q.w());
      y0 = std::min(y0, q.y() / q.w());
      y1 = std::max(y1, q.y() / q.w());
    }
    const float fx0 = -1 + 2 * m.left, fx1 = 1 - 2 * m.right, fy0 = -1 + 2 * m.bottom,
                fy1 = 1 - 2 * m.top;
    EXPECT_GE(x0, fx0 - 0.01f);
    EXPECT_LE(x1, fx1 + 0.01f);
    EXPECT_GE(y0, fy0 - 0.01f);
    EXPECT_LE(y1, fy1 + 0.01f);
    const bool fills_width = x1 - x0 > 0.98f * (fx1 - fx0),
               fills_height = y1 - y0 > 0.98f * (fy1 - fy0);
    EXPECT_TRUE(fills_width || fills_height) << x0 << " " << x1 << " " << y0 << " " << y1;
  }
}

}  // namespace
}  // namespace sulci
