#include "render/surface_renderer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/atomic_file.h"
#include "common/png_image.h"
#include "render/colormap.h"
#include "render/offscreen_context.h"
#include "sim/analysis/surface_snapshot_builder.h"
#include "sim/dynamics/simulation.h"
#include "synthetic_surface.h"

#ifndef SULCI_GOLDEN_DIR
#error "SULCI_GOLDEN_DIR must name tests/render/goldens"
#endif

namespace sulci {
namespace {

// block: frame the whole block (1), the surface (0), or as the settings say (-1).
RgbaImage render(const SurfaceSnapshot& s, const RenderSettings& settings, CameraPreset view, int w,
                 int h, int block = -1) {
  OffscreenContext context(w, h);
  SurfaceRenderer renderer(context.gl());
  renderer.set_surface(s);
  // As sulci render frames it: the whole block where the cut sides are drawn.
  if (block < 0) block = settings.sides && !s.sides.empty();
  const OrbitCamera cam = (block ? OrbitCamera::framing_whole_block : OrbitCamera::framing)(
      view, settings.tile ? 2 * s.box_x : s.box_x, settings.tile ? 2 * s.box_y : s.box_y,
      s.mean_height);
  renderer.draw(settings, cam, w, h);
  return {w, h, renderer.read_pixels(w, h)};
}

// A flat, level surface under uniform stress shows, at the image centre,
// exactly the colormap's colour for that stress: nothing is fitted.
TEST(SurfaceRenderer, FlatUniformStressShowsTheColormapColourAtTheCentre) {
  const float stress = 1.7f;
  const SurfaceSnapshot s = testing::synthetic_surface(
      8, 16.0f, [](float, float) { return 5.0f; }, [&](float, float) { return stress; });
  for (int samples : {0, 4}) {
    RenderSettings settings;
    settings.auto_range = false;
    settings.range_lo = 0.0f;
    settings.range_hi = 4.0f;
    settings.samples = samples;
    settings.color_bar = settings.caption = false;
    const RgbaImage img = render(s, settings, CameraPreset::kTop, 64, 48);
    const std::uint8_t* p = &img.pixels[(std::size_t(24) * 64 + 32) * 4];
    const Rgb8 want = colormap_color(stress / 4.0f);
    EXPECT_NEAR(p[0], want.r, 1) << "samples " << samples;
    EXPECT_NEAR(p[1], want.g, 1);
    EXPECT_NEAR(p[2], want.b, 1);
  }
}

TEST(SurfaceRenderer, ImagesComeOutTopDown) {
  // The surface fills the lower half of a top view only if rows are flipped:
  // a surface tilted up towards +y is brighter at the top of the image.
  const SurfaceSnapshot s = testing::synthetic_surface(
      8, 16.0f, [](float, float) { return 5.0f; }, [](float, float y) { return y; });
  RenderSettings settings;
  settings.field = SurfaceField::kHeight;
  settings.auto_range = false;
  settings.range_lo = 0.0f;
  settings.range_hi = 16.0f;
  settings.color_bar = settings.caption = false;
  const RgbaImage img = render(s, settings, CameraPreset::kTop, 64, 64);
  const auto lightness_at = [&](int y) {
    const std::uint8_t* p = &img.pixels[(std::size_t(y) * 64 + 32) * 4];
    return lightness_of({p[0], p[1], p[2]});
  };
  EXPECT_GT(lightness_at(12), lightness_at(52) + 20.0) << "high y must be at the top of the image";
}

struct Comparison {
  int worst = 0;
  double fraction_over = 0;
  RgbaImage diff;
};

Comparison compare(const RgbaImage& a, const RgbaImage& b, int threshold) {
  Comparison c;
  c.diff = a;
  std::size_t over = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    int d = 0;
    for (int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(int(a.pixels[i + k]) - int(b.pixels[i + k])));
    c.worst = std::max(c.worst, d);
    over += d > threshold;
    const std::uint8_t shown = std::uint8_t(std::min(255, d * 8));
    c.diff.pixels[i] = shown;
    c.diff.pixels[i + 1] = shown;
    c.diff.pixels[i + 2] = shown;
    c.diff.pixels[i + 3] = 255;
  }
  c.fraction_over = double(over) / double(a.pixels.size() / 4);
  return c;
}

// Compares with tests/render/goldens/NAME.png: at most `max_fraction` of the
// pixels may differ by more than `threshold` in any channel. Set
// SULCI_UPDATE_GOLDENS=1 to write the goldens instead.
void expect_matches_golden(const RgbaImage& actual, const std::string& name, int threshold,
                           double max_fraction) {
  const std::string golden_path = std::string(SULCI_GOLDEN_DIR) + "/" + name + ".png";
  if (std::getenv("SULCI_UPDATE_GOLDENS")) {
    write_png(golden_path, actual);
    std::printf("wrote golden %s\n", golden_path.c_str());
    return;
  }
  const std::string out_dir = ::testing::TempDir() + "/sulci_render_failures";
  std::filesystem::create_directories(out_dir);
  const std::string actual_path = out_dir + "/" + name + ".actual.png";
  std::ifstream in(golden_path, std::ios::binary);
  if (!in) {
    write_png(actual_path, actual);
    FAIL() << "golden " << golden_path << " is missing; the actual image is " << actual_path
           << " (regenerate with SULCI_UPDATE_GOLDENS=1 ctest -R Golden)";
  }
  std::stringstream bytes;
  bytes << in.rdbuf();
  RgbaImage golden;
  ASSERT_TRUE(decode_png(bytes.str(), &golden)) << golden_path << " is not a PNG";
  ASSERT_EQ(golden.width, actual.width);
  ASSERT_EQ(golden.height, actual.height);
  const Comparison c = compare(actual, golden, threshold);
  if (c.fraction_over > max_fraction) {
    const std::string diff_path = out_dir + "/" + name + ".diff.png";
    write_png(actual_path, actual);
    write_png(diff_path, c.diff);
    ADD_FAILURE() << name << ": " << 100.0 * c.fraction_over << "% of pixels differ by more than "
                  << threshold << " (largest " << c.worst << "); allowed " << 100.0 * max_fraction
                  << "%. Actual: " << actual_path << ", diff: " << diff_path;
  }
}

TEST(GoldenImages, AnalyticEggCrateSurface) {
  const float box = 24.0f, k = 2.0f * 3.14159265f / 12.0f;
  const SurfaceSnapshot s = testing::synthetic_surface(
      48, box, [&](float x, float y) { return 10.0f + 1.5f * std::sin(k * x) * std::cos(k * y); },
      [&](float x, float y) { return 2.0f + std::sin(k * x) * std::cos(k * y); });
  RenderSettings settings;
  settings.auto_range = false;
  settings.range_lo = 1.0f;
  settings.range_hi = 3.0f;
  settings.caption = false;
  expect_matches_golden(render(s, settings, CameraPreset::kOblique, 320, 240), "egg_crate_oblique",
                        16, 0.002);
  settings.tile = true;
  settings.field = SurfaceField::kHeight;
  settings.range_lo = 8.5f;
  settings.range_hi = 11.5f;
  expect_matches_golden(render(s, settings, CameraPreset::kTop, 240, 240), "egg_crate_top_tiled",
                        16, 0.002);
}

TEST(GoldenImages, ShortSeededRun) {
  omp_set_num_threads(1);
  Scenario sc;
  sc.mesh.nx = sc.mesh.ny = 16;
  sc.mesh.nz = 5;
  sc.load.lambda_x = sc.load.lambda_y = 0.6;
  sc.perturbation.amplitude = 0.3;
  sc.perturbation.seed = 11;
  Simulation sim(sc);
  sim.advance(150);
  omp_set_num_threads(2);
  RenderSettings settings;
  settings.field = SurfaceField::kHeight;
  settings.sides = false;  // this golden predates the cut sides (CutSides below has them)
  expect_matches_golden(
      render(make_surface_snapshot(sim), settings, CameraPreset::kOblique, 320, 240),
      "seeded_run_oblique", 16, 0.002);
}

// A layer with two grooves cut into it by a prescribed displacement (no
// dynamics, so the golden does not move when the integrator changes): an
// I-shaped groove along y at x = 0.35 L, which crosses the faces y = 0 and
// y = L, and one along x at y = 0.6 L, which crosses x = 0 and x = L. Each
// narrows and deepens towards the surface like a sulcus.
Simulation& grooved_layer(MeshKind kind) {
  static std::unique_ptr<Simulation> cached[2];
  std::unique_ptr<Simulation>& sim = cached[kind == MeshKind::kHex ? 1 : 0];
  if (sim) return *sim;
  Scenario sc;
  sc.mesh.kind = kind;
  sc.mesh.nx = kind == MeshKind::kHex ? 30 : 28;
  sc.mesh.ny = 28;
  sc.mesh.nz = 9;
  sc.load.lambda_x = sc.load.lambda_y = 0.6;
  sc.perturbation.amplitude = 0.0;
  sim = std::make_unique<Simulation>(sc);
  DynamicState st = sim->state();
  const TetMesh& m = sim->mesh();
  double top = 0;
  for (std::size_t n = 0; n < st.x.size() / 3; ++n) top = std::max(top, st.x[3 * n + 2]);
  const double w = 1.2, depth = 0.45 * top;
  for (std::size_t n = 0; n < st.x.size() / 3; ++n) {
    double* p = &st.x[3 * n];
    const double up = (p[2] / top) * (p[2] / top);
    const double gx = p[0] - 0.35 * m.box_x, gy = p[1] - 0.6 * m.box_y;
    const double bx = std::exp(-gx * gx / (w * w)), by = std::exp(-gy * gy / (w * w));
    p[2] -= depth * up * std::max(bx, by);
    p[0] -= 0.6 * gx * bx * up;  // the walls close in towards the cusp
    p[1] -= 0.6 * gy * by * up;
  }
  sim->restore(st);
  return *sim;
}

TEST(GoldenImages, CutSidesShowTheDepthOfEachGroove) {
  omp_set_num_threads(1);
  const SurfaceSnapshot rect = make_surface_snapshot(grooved_layer(MeshKind::kRect));
  const SurfaceSnapshot hex = make_surface_snapshot(grooved_layer(MeshKind::kHex));
  omp_set_num_threads(2);
  RenderSettings settings;
  settings.caption = settings.color_bar = false;
  settings.auto_range = false;
  settings.range_lo = 0.0f;
  settings.range_hi = 16.0f;
  expect_matches_golden(render(rect, settings, CameraPreset::kOblique, 320, 240),
                        "cut_sides_oblique_stress", 16, 0.002);
  settings.field = SurfaceField::kHeight;
  settings.range_lo = -8.0f;
  settings.range_hi = 0.5f;
  expect_matches_golden(render(hex, settings, CameraPreset::kOblique, 320, 240),
                        "cut_sides_oblique_height_hex", 16, 0.002);
  settings.field = SurfaceField::kContact;
  settings.auto_range = true;
  settings.tile = true;
  expect_matches_golden(render(rect, settings, CameraPreset::kOblique, 320, 240),
                        "cut_sides_oblique_contact_tiled", 16, 0.002);
}

// With the sides on, the cut shows below the surface's front edge; off, the
// background does; and the top view, which looks down on the block, is the
// same either way.
TEST(CutSides, AreDrawnOnlyWhenAskedAndHiddenFromAbove) {
  omp_set_num_threads(1);
  const SurfaceSnapshot s = make_surface_snapshot(grooved_layer(MeshKind::kRect));
  omp_set_num_threads(2);
  RenderSettings settings;
  settings.caption = settings.color_bar = false;
  settings.field = SurfaceField::kHeight;  // the sides run to the top of the colormap's range
  settings.auto_range = false;
  settings.range_lo = -12.0f;
  settings.range_hi = 0.5f;
  const RgbaImage with = render(s, settings, CameraPreset::kOblique, 160, 120, 1);
  settings.sides = false;
  const RgbaImage without = render(s, settings, CameraPreset::kOblique, 160, 120, 1);
  EXPECT_GT(compare(with, without, 16).fraction_over, 0.05) << "the sides cover part of the view";
  const RgbaImage top_without = render(s, settings, CameraPreset::kTop, 120, 120);
  settings.sides = true;
  const RgbaImage top_with = render(s, settings, CameraPreset::kTop, 120, 120);
  EXPECT_LT(compare(top_with, top_without, 16).fraction_over, 0.01);
}

}  // namespace
}  // namespace sulci
