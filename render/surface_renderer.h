#pragma once
/// @file surface_renderer.h
/// Draws a SurfaceSnapshot: the surface coloured by one field through the
/// project's colormap, lit so that sulci read at a glance, with the block's
/// cut sides, optionally tiled 2 x 2 across the periodic box, with a colour
/// bar and a caption. It draws
/// into whatever framebuffer is bound (a GLFW window or an OSMesa buffer).

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/surface_snapshot.h"
#include "render/gl_api.h"
#include "render/orbit_camera.h"

namespace sulci {

/// A GL failure: shader compilation, missing functions, no context.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What to draw and how.
struct RenderSettings {
  SurfaceField field = SurfaceField::kCompressiveStress;
  bool auto_range = true;                  ///< colour range from the data (2nd to 98th percentile)
  float range_lo = 0.0f, range_hi = 1.0f;  ///< used when !auto_range
  /// Range and bar mark fixed by the homogeneous state (physical_range() in
  /// render/view_annotations.h); overrides auto_range and range_lo/hi.
  bool physical_range = false;
  bool tile = false;  ///< draw the periodic cell 2 x 2
  bool color_bar = true;
  bool caption = true;  ///< step, stretch and U/U_ref in the top-left corner
  /// The block's cut side faces and base (SurfaceSnapshot::sides), as in the
  /// paper's Fig. 1, so the depth of each sulcus shows in the cut. Coloured
  /// by the same field where the volume defines it, neutral grey otherwise.
  bool sides = true;
  /// Drawn as the caption instead of the default one when not empty (ASCII).
  std::string caption_text;
  /// A value marked on the colour bar with a longer tick and `bar_mark_label`
  /// (when finite and inside the range), e.g. the homogeneous state's stress.
  float bar_mark = std::numeric_limits<float>::quiet_NaN();
  std::string bar_mark_label;
  int samples = 4;  ///< multisampling (0 or 1: none)
  /// Lower-left corner of the drawing in the bound framebuffer (GL's pixel
  /// origin): a window draws the layer beside its panel.
  int origin_x = 0, origin_y = 0;
};

class SurfaceRenderer {
 public:
  /// Compiles the shaders in the current context. Throws RenderError.
  explicit SurfaceRenderer(const GlApi& gl);
  ~SurfaceRenderer();
  SurfaceRenderer(const SurfaceRenderer&) = delete;
  SurfaceRenderer& operator=(const SurfaceRenderer&) = delete;

  /// Take a new surface (normals and cavity shading are computed here).
  void set_surface(const SurfaceSnapshot& snapshot);
  const SurfaceSnapshot& surface() const { return snapshot_; }

  /// The 2nd and 98th percentile of a field on the current surface.
  std::pair<float, float> data_range(SurfaceField field) const;
  /// The range a draw with these settings uses.
  std::pair<float, float> color_range(const RenderSettings& settings) const;

  /// Draw into the bound framebuffer of size width x height.
  void draw(const RenderSettings& settings, const OrbitCamera& camera, int width, int height);

  /// The bound framebuffer's pixels, RGBA, rows top-down.
  std::vector<std::uint8_t> read_pixels(int width, int height) const;
  /// The pixels of the rectangle whose lower-left corner is (x, y) in GL's origin.
  std::vector<std::uint8_t> read_pixels(int x, int y, int width, int height) const;

 private:
  void upload_vertices(SurfaceField field);
  void upload_side_vertices(SurfaceField field);
  /// Multisampled buffers of this size; false (and none kept) where they do not fit.
  bool ensure_msaa(int width, int height, int samples);
  void draw_overlay(const RenderSettings& settings, int width, int height);

  const GlApi& gl_;
  SurfaceSnapshot snapshot_;
  std::vector<float> normal_, cavity_, side_normal_;
  int uploaded_field_ = -1;
  GLuint surface_program_ = 0, overlay_program_ = 0;
  GLuint surface_vao_ = 0, surface_vbo_ = 0, surface_ibo_ = 0;
  GLuint side_vao_ = 0, side_vbo_ = 0, side_ibo_ = 0;
  GLuint overlay_vao_ = 0, overlay_vbo_ = 0;
  GLuint colormap_texture_ = 0;
  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  int msaa_w_ = 0, msaa_h_ = 0, msaa_samples_ = 0;
};

}  // namespace sulci
