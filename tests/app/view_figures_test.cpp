#include "app/gui/view_figures.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "render/view_annotations.h"
#include "sim/analysis/surface_snapshot_builder.h"
#include "sim/core/homogeneous_state.h"

namespace sulci {
namespace {

TEST(ViewFigures, HomogeneousStressIsTheFlatLayersStress) {
  const NeoHookean rubber{1.0, 30.0};
  // The flat 64 x 64 x 9 layer's surface stress at 0.54 reads 10.549 in the window.
  EXPECT_NEAR(homogeneous_compressive_stress(rubber, 0.54, 0.54), 10.549, 0.01);
  EXPECT_NEAR(homogeneous_compressive_stress(rubber, 1.0, 1.0), 0.0, 1e-9);
  // More squeezed, more stress; the larger of the two lateral compressions counts.
  EXPECT_GT(homogeneous_compressive_stress(rubber, 0.5, 0.5),
            homogeneous_compressive_stress(rubber, 0.6, 0.6));
  EXPECT_GT(homogeneous_compressive_stress(rubber, 0.6, 1.0), 0.0);
}

TEST(ViewFigures, PhysicalRangeIsTwiceTheFlatValueAndMarksIt) {
  SurfaceSnapshot snap;
  snap.flat_stress = 7.5f;
  snap.flat_energy_density = 2.0f;
  snap.mean_height = 8.0f;
  PhysicalRange r = physical_range(snap, SurfaceField::kCompressiveStress);
  EXPECT_FLOAT_EQ(r.lo, 0.0f);
  EXPECT_FLOAT_EQ(r.hi, float(kPhysicalRangeMultiple * 7.5));
  EXPECT_FLOAT_EQ(r.mark, 7.5f);
  EXPECT_STREQ(r.label, "flat");
  r = physical_range(snap, SurfaceField::kEnergyDensity);
  EXPECT_FLOAT_EQ(r.hi, float(kPhysicalRangeMultiple * 2.0));
  r = physical_range(snap, SurfaceField::kHeight);
  EXPECT_FLOAT_EQ(r.lo, float(-kHeightRangeFraction * 8.0));
  EXPECT_FLOAT_EQ(r.hi, float(kHeightRangeFraction * 8.0));
  EXPECT_FLOAT_EQ(r.mark, 0.0f);
  r = physical_range(snap, SurfaceField::kContact);
  EXPECT_FLOAT_EQ(r.lo, 0.0f);
  EXPECT_FLOAT_EQ(r.hi, 1.0f);
  EXPECT_FALSE(std::isfinite(r.mark));
  // Uncompressed, the flat state is stress free: the range keeps a span, unmarked.
  snap.flat_stress = 0.0f;
  r = physical_range(snap, SurfaceField::kCompressiveStress);
  EXPECT_GT(r.hi, r.lo);
  EXPECT_FALSE(std::isfinite(r.mark));
}

// The snapshot of a real layer carries the homogeneous values its stretch
// and material give, and its counts.
TEST(ViewFigures, SnapshotsCarryTheFlatValuesOfTheirStretch) {
  Scenario sc;
  sc.mesh.nx = sc.mesh.ny = 8;
  sc.mesh.nz = 3;
  sc.material.K = 10.0;
  sc.load.lambda_x = 0.6;
  sc.load.lambda_y = 0.7;
  sc.perturbation.amplitude = 0.0;
  Simulation sim(sc);
  const SurfaceSnapshot s = make_surface_snapshot(sim);
  const NeoHookean m{1.0, 10.0};
  EXPECT_NEAR(s.flat_stress, homogeneous_compressive_stress(m, 0.6, 0.7), 1e-5);
  EXPECT_NEAR(s.flat_energy_density, homogeneous_energy_density(m, 0.6, 0.7), 1e-5);
  EXPECT_EQ(s.sulci_I, 0);
  EXPECT_EQ(s.sulci_Y, 0);
  // The flat layer's surface stress is the homogeneous one: it sits on the mark.
  const auto& stress = s.field[int(SurfaceField::kCompressiveStress)];
  for (float v : stress) EXPECT_NEAR(v, s.flat_stress, 1e-3 * s.flat_stress);
}

TEST(ViewFigures, ChoosingARangeModeSetsTheRendererSettings) {
  RenderSettings s;
  choose_color_range(ColorRangeMode::kPhysical, 0, 1, s);
  EXPECT_TRUE(s.physical_range);
  EXPECT_FALSE(s.auto_range);
  choose_color_range(ColorRangeMode::kPercentile, 0, 1, s);
  EXPECT_FALSE(s.physical_range);
  EXPECT_TRUE(s.auto_range);
  choose_color_range(ColorRangeMode::kManual, 2, 5, s);
  EXPECT_FALSE(s.physical_range || s.auto_range);
  EXPECT_FLOAT_EQ(s.range_lo, 2.0f);
  EXPECT_FLOAT_EQ(s.range_hi, 5.0f);
}

TEST(ViewFigures, CaptionNamesBothStretchesOnlyWhenTheyDiffer) {
  SurfaceSnapshot snap;
  snap.step = 1200;
  snap.lambda_x = snap.lambda_y = 0.54;
  snap.energy_ratio = 0.97;
  snap.sulci_I = 10;
  snap.sulci_Y = 2;
  EXPECT_EQ(caption_text(snap), "step 1200   lambda 0.540   U/U_ref 0.9700   10 I 2 Y");
  snap.lambda_y = 1.0;
  EXPECT_EQ(caption_text(snap),
            "step 1200   lambda_x 0.540  lambda_y 1.000   U/U_ref 0.9700   10 I 2 Y");
  // Counts not measured: not shown.
  snap.sulci_I = snap.sulci_Y = -1;
  EXPECT_EQ(caption_text(snap), "step 1200   lambda_x 0.540  lambda_y 1.000   U/U_ref 0.9700");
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
