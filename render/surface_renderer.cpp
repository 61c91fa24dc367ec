#include "render/surface_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "render/colormap.h"
#include "render/shaders.h"
#include "render/text_quads.h"
#include "render/view_annotations.h"

namespace sulci {

namespace {

// Throws with the GL info log when a shader or program reports failure.
template <class GetStatus, class GetLog>
void require_ok(GLuint object, GLenum status, GetStatus get_status, GetLog get_log,
                const std::string& what) {
  GLint ok = 0;
  get_status(object, status, &ok);
  if (ok) return;
  char log[2048];
  get_log(object, GLsizei(sizeof log), nullptr, log);
  throw RenderError(what + ": " + log);
}

GLuint compile(const GlApi& gl, GLenum type, const char* source, const char* name) {
  const GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  require_ok(s, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog,
             std::string("shader ") + name + " does not compile");
  return s;
}

GLuint link(const GlApi& gl, const char* vs, const char* fs, const char* name) {
  const GLuint v = compile(gl, GL_VERTEX_SHADER, vs, name),
               f = compile(gl, GL_FRAGMENT_SHADER, fs, name);
  const GLuint p = gl.CreateProgram();
  gl.AttachShader(p, v);
  gl.AttachShader(p, f);
  gl.LinkProgram(p);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  require_ok(p, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog,
             std::string("program ") + name + " does not link");
  return p;
}

// Overlay vertex: pixel position, colour, colormap coordinate (v < 0: flat colour).
struct OverlayVertex {
  float x, y;
  float r, g, b, a;
  float u, v;
};

void add_quad(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1,
              const float rgba[4], float u_top = 0, float u_bottom = 0, bool mapped = false) {
  const float v = mapped ? 0.5f : -1.0f;
  const OverlayVertex a{x0, y0, rgba[0], rgba[1], rgba[2], rgba[3], u_top, v};
  const OverlayVertex b{x1, y0, rgba[0], rgba[1], rgba[2], rgba[3], u_top, v};
  const OverlayVertex c{x1, y1, rgba[0], rgba[1], rgba[2], rgba[3], u_bottom, v};
  const OverlayVertex d{x0, y1, rgba[0], rgba[1], rgba[2], rgba[3], u_bottom, v};
  out.insert(out.end(), {a, b, c, a, c, d});
}

// Enough significant digits that ticks `span` apart read differently.
std::string format_value(float v, float span) {
  const double mag = std::max(std::abs(double(v)), 1e-30),
               step = std::max(double(span) / 4.0, 1e-30);
  const int digits = std::clamp(int(std::ceil(std::log10(mag / step))) + 1, 3, 7);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
  return buf;
}

constexpr float kBackground[3] = {0.13f, 0.14f, 0.17f};

}  // namespace

SurfaceRenderer::SurfaceRenderer(const GlApi& gl) : gl_(gl) {
  surface_program_ = link(gl, shaders::surface_vert, shaders::surface_frag, "surface");
  overlay_program_ = link(gl, shaders::overlay_vert, shaders::overlay_frag, "overlay");
  // The surface and the cut sides share one vertex layout: position,
  // normal, field value, cavity shading.
  const auto make_mesh_buffers = [&gl](GLuint* vao, GLuint* vbo, GLuint* ibo) {
    gl.GenVertexArrays(1, vao);
    gl.GenBuffers(1, vbo);
    gl.GenBuffers(1, ibo);
    gl.BindVertexArray(*vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, *vbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, *ibo);
    const GLsizei stride = 8 * sizeof(float);
    const GLint sizes[4] = {3, 3, 1, 1};
    const std::size_t offsets[4] = {0, 3, 6, 7};
    for (GLuint k = 0; k < 4; ++k) {
      gl.EnableVertexAttribArray(k);
      gl.VertexAttribPointer(k, sizes[k], GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(offsets[k] * sizeof(float)));
    }
  };
  make_mesh_buffers(&surface_vao_, &surface_vbo_, &surface_ibo_);
  make_mesh_buffers(&side_vao_, &side_vbo_, &side_ibo_);
  gl.GenVertexArrays(1, &overlay_vao_);
  gl.GenBuffers(1, &overlay_vbo_);
  gl.BindVertexArray(overlay_vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  const GLint osizes[3] = {2, 4, 2};
  const std::size_t ooffsets[3] = {0, 2, 6};
  for (GLuint k = 0; k < 3; ++k) {
    gl.EnableVertexAttribArray(k);
    gl.VertexAttribPointer(k, osizes[k], GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                           reinterpret_cast<const void*>(ooffsets[k] * sizeof(float)));
  }
  gl.BindVertexArray(0);

  // The colormap as a 256 x 1 texture, looked up with nearest filtering so a
  // value shows exactly its table entry.
  std::vector<std::uint8_t> texels;
  for (const Rgb8& c : colormap_table()) texels.insert(texels.end(), {c.r, c.g, c.b, 255});
  gl.GenTextures(1, &colormap_texture_);
  gl.BindTexture(GL_TEXTURE_2D, colormap_texture_);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (gl.GetError() != GL_NO_ERROR) throw RenderError("OpenGL error while setting up the renderer");
}

SurfaceRenderer::~SurfaceRenderer() {
  gl_.DeleteProgram(surface_program_);
  gl_.DeleteProgram(overlay_program_);
  gl_.DeleteVertexArrays(1, &surface_vao_);
  gl_.DeleteVertexArrays(1, &side_vao_);
  gl_.DeleteBuffers(1, &side_vbo_);
  gl_.DeleteBuffers(1, &side_ibo_);
  gl_.DeleteVertexArrays(1, &overlay_vao_);
  gl_.DeleteBuffers(1, &surface_vbo_);
  gl_.DeleteBuffers(1, &surface_ibo_);
  gl_.DeleteBuffers(1, &overlay_vbo_);
  gl_.DeleteTextures(1, &colormap_texture_);
  if (msaa_fbo_) {
    gl_.DeleteFramebuffers(1, &msaa_fbo_);
    gl_.DeleteRenderbuffers(1, &msaa_color_);
    gl_.DeleteRenderbuffers(1, &msaa_depth_);
  }
}

void SurfaceRenderer::set_surface(const SurfaceSnapshot& s) {
  snapshot_ = s;
  const std::size_t nv = s.vertex_count();
  // Area-weighted normals, summed per lattice node so the repeated seam
  // vertices get the same normal as the ones they repeat.
  std::vector<Eigen::Vector3f> node_normal(std::size_t(s.nx) * s.ny, Eigen::Vector3f::Zero());
  auto node_of = [&](std::uint32_t g) {
    const int i = int(g) % (s.nx + 1), j = int(g) / (s.nx + 1);
    return std::size_t((j % s.ny) * s.nx + i % s.nx);
  };
  auto pos = [&](std::uint32_t g) { return Eigen::Vector3f(&s.position[3 * std::size_t(g)]); };
  for (std::size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
    const std::uint32_t a = s.triangles[t], b = s.triangles[t + 1], c = s.triangles[t + 2];
    const Eigen::Vector3f n = (pos(b) - pos(a)).cross(pos(c) - pos(a));
    for (std::uint32_t g : {a, b, c}) node_normal[node_of(g)] += n;
  }
  normal_.resize(3 * nv);
  cavity_.resize(nv);
  const float a = s.nx > 0 ? s.box_x / float(s.nx) : 1.0f;
  const float depth_scale = std::max(3.0f * a, 0.2f * s.mean_height);
  for (std::size_t g = 0; g < nv; ++g) {
    Eigen::Vector3f n = node_normal[node_of(std::uint32_t(g))];
    n = n.norm() > 0 ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f(0, 0, 1);
    for (int k = 0; k < 3; ++k) normal_[3 * g + k] = n[k];
    // Darken by depth below the mean surface: sulci read as dark lines.
    const float depth =
        std::clamp((s.mean_height - s.position[3 * g + 2]) / depth_scale, 0.0f, 1.0f);
    cavity_[g] = 1.0f - 0.55f * depth * depth * (3.0f - 2.0f * depth);
  }
  // The cut sides: area-weighted normals within each face (no vertex is
  // shared between faces, so the block keeps sharp edges).
  const SideFaces& f = s.sides;
  side_normal_.assign(3 * f.vertex_count(), 0.0f);
  auto side_pos = [&](std::uint32_t v) { return Eigen::Vector3f(&f.position[3 * std::size_t(v)]); };
  for (std::size_t t = 0; t + 2 < f.triangles.size(); t += 3) {
    const std::uint32_t v0 = f.triangles[t], v1 = f.triangles[t + 1], v2 = f.triangles[t + 2];
    const Eigen::Vector3f n = (side_pos(v1) - side_pos(v0)).cross(side_pos(v2) - side_pos(v0));
    for (std::uint32_t v : {v0, v1, v2})
      for (int k = 0; k < 3; ++k) side_normal_[3 * std::size_t(v) + std::size_t(k)] += n[k];
  }
  for (std::size_t v = 0; v < f.vertex_count(); ++v) {
    Eigen::Map<Eigen::Vector3f> n(&side_normal_[3 * v]);
    if (n.norm() > 0)
      n.normalize();
    else
      n = Eigen::Vector3f(0, 0, 1);
  }
  gl_.BindVertexArray(surface_vao_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, surface_ibo_);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(s.triangles.size() * sizeof(std::uint32_t)),
                 s.triangles.data(), GL_STATIC_DRAW);
  gl_.BindVertexArray(side_vao_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, side_ibo_);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(f.triangles.size() * sizeof(std::uint32_t)),
                 f.triangles.data(), GL_STATIC_DRAW);
  gl_.BindVertexArray(0);
  uploaded_field_ = -1;
}

void SurfaceRenderer::upload_vertices(SurfaceField field) {
  const std::size_t nv = snapshot_.vertex_count();
  std::vector<float> data(8 * nv);
  const std::vector<float>& value = snapshot_.field[int(field)];
  for (std::size_t g = 0; g < nv; ++g) {
    float* d = &data[8 * g];
    for (int k = 0; k < 3; ++k) {
      d[k] = snapshot_.position[3 * g + k];
      d[3 + k] = normal_[3 * g + k];
    }
    d[6] = g < value.size() ? value[g] : 0.0f;
    d[7] = cavity_[g];
  }
  gl_.BindBuffer(GL_ARRAY_BUFFER, surface_vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_DYNAMIC_DRAW);
  upload_side_vertices(field);
  uploaded_field_ = int(field);
}

void SurfaceRenderer::upload_side_vertices(SurfaceField field) {
  const SideFaces& f = snapshot_.sides;
  const std::size_t nv = f.vertex_count();
  std::vector<float> data(8 * nv);
  const std::vector<float>& value = f.field[int(field)];
  for (std::size_t v = 0; v < nv; ++v) {
    float* d = &data[8 * v];
    for (int k = 0; k < 3; ++k) {
      d[k] = f.position[3 * v + std::size_t(k)];
      d[3 + k] = side_normal_[3 * v + std::size_t(k)];
    }
    d[6] = v < value.size() ? value[v] : 0.0f;  // a field the volume lacks is drawn neutral
    d[7] = 1.0f;                                // no cavity shading: the cut shows the depth
  }
  gl_.BindBuffer(GL_ARRAY_BUFFER, side_vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_DYNAMIC_DRAW);
}

std::pair<float, float> SurfaceRenderer::data_range(SurfaceField field) const {
  // The 2nd and 98th percentiles: the cusp nodes at the bottom of sulci carry
  // extreme stress and would otherwise squeeze the rest into one colour.
  std::vector<float> v = snapshot_.field[int(field)];
  if (v.empty()) return {0.0f, 1.0f};
  const std::size_t lo = v.size() / 50, hi = v.size() - 1 - v.size() / 50;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(lo), v.end());
  const float vlo = v[lo];
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(hi), v.end());
  return {vlo, v[hi]};
}

std::pair<float, float> SurfaceRenderer::color_range(const RenderSettings& s) const {
  if (s.physical_range) {
    const PhysicalRange r = physical_range(snapshot_, s.field);
    return {r.lo, r.hi};
  }
  if (!s.auto_range) return {s.range_lo, s.range_hi};
  if (s.field == SurfaceField::kContact) return {0.0f, 1.0f};
  // A (nearly) uniform field gets a small span around its value, so the bar
  // does not print rounding noise.
  auto [lo, hi] = data_range(s.field);
  const float mid = 0.5f * (lo + hi), min_span = 1e-6f + 1e-4f * std::abs(mid);
  if (hi - lo < min_span) return {mid - 0.5f * min_span, mid + 0.5f * min_span};
  return {lo, hi};
}

bool SurfaceRenderer::ensure_msaa(int width, int height, int samples) {
  if (msaa_fbo_ && width == msaa_w_ && height == msaa_h_ && samples == msaa_samples_) return true;
  if (!msaa_fbo_) {
    gl_.GenFramebuffers(1, &msaa_fbo_);
    gl_.GenRenderbuffers(1, &msaa_color_);
    gl_.GenRenderbuffers(1, &msaa_depth_);
  }
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    // Too large to multisample here (memory): free it, draw without.
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.DeleteFramebuffers(1, &msaa_fbo_);
    gl_.DeleteRenderbuffers(1, &msaa_color_);
    gl_.DeleteRenderbuffers(1, &msaa_depth_);
    msaa_fbo_ = msaa_color_ = msaa_depth_ = 0;
    return false;
  }
  msaa_w_ = width;
  msaa_h_ = height;
  msaa_samples_ = samples;
  return true;
}

void SurfaceRenderer::draw(const RenderSettings& settings, const OrbitCamera& camera, int width,
                           int height) {
  const bool msaa = settings.samples > 1 && ensure_msaa(width, height, settings.samples);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa ? msaa_fbo_ : 0);
  // The multisampled buffer is the drawing's size; its blit puts it in place.
  const int ox = msaa ? 0 : settings.origin_x, oy = msaa ? 0 : settings.origin_y;
  gl_.Viewport(ox, oy, width, height);
  gl_.ClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);

  if (!snapshot_.triangles.empty()) {
    if (uploaded_field_ != int(settings.field)) upload_vertices(settings.field);
    const auto [lo, hi] = color_range(settings);
    const Eigen::Matrix4f vp = camera.projection(float(width) / float(height)) * camera.view();
    const Eigen::Vector3f light = Eigen::Vector3f(0.3f, -0.5f, 1.0f).normalized();
    gl_.UseProgram(surface_program_);
    gl_.UniformMatrix4fv(gl_.GetUniformLocation(surface_program_, "u_view_projection"), 1, GL_FALSE,
                         vp.data());
    gl_.Uniform2f(gl_.GetUniformLocation(surface_program_, "u_range"), lo, hi);
    gl_.Uniform3f(gl_.GetUniformLocation(surface_program_, "u_light"), light.x(), light.y(),
                  light.z());
    gl_.Uniform1f(gl_.GetUniformLocation(surface_program_, "u_ambient"), 0.3f);
    gl_.Uniform1i(gl_.GetUniformLocation(surface_program_, "u_colormap"), 0);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, colormap_texture_);
    const GLint offset = gl_.GetUniformLocation(surface_program_, "u_tile_offset");
    const GLint neutral = gl_.GetUniformLocation(surface_program_, "u_neutral");
    const int tiles = settings.tile ? 2 : 1;
    const SideFaces& sides = snapshot_.sides;
    const bool draw_sides = settings.sides && !sides.empty();
    // Tiled, each copy draws its own sides: those between copies lie inside
    // the block and are hidden by its outer faces and top.
    for (int ty = 0; ty < tiles; ++ty)
      for (int tx = 0; tx < tiles; ++tx) {
        gl_.Uniform2f(offset, float(tx) * snapshot_.box_x, float(ty) * snapshot_.box_y);
        gl_.Uniform1i(neutral, 0);
        gl_.BindVertexArray(surface_vao_);
        gl_.DrawElements(GL_TRIANGLES, GLsizei(snapshot_.triangles.size()), GL_UNSIGNED_INT,
                         nullptr);
        if (!draw_sides) continue;
        gl_.Uniform1i(neutral, sides.field[int(settings.field)].empty() ? 1 : 0);
        gl_.BindVertexArray(side_vao_);
        gl_.DrawElements(GL_TRIANGLES, GLsizei(sides.triangles.size()), GL_UNSIGNED_INT, nullptr);
      }
  }
  draw_overlay(settings, width, height);
  if (msaa) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl_.BlitFramebuffer(0, 0, width, height, settings.origin_x, settings.origin_y,
                        settings.origin_x + width, settings.origin_y + height, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  gl_.BindVertexArray(0);
}

void SurfaceRenderer::draw_overlay(const RenderSettings& settings, int width, int height) {
  std::vector<OverlayVertex> quads;
  const float white[4] = {0.92f, 0.92f, 0.92f, 1.0f};
  auto add_text = [&](const std::string& text, float x, float y, float size) {
    for (const PixelRect& r : text_rects(text, x, y, size))
      add_quad(quads, r.x0, r.y0, r.x1, r.y1, white);
  };
  const float scale = std::clamp(float(height) / 360.0f, 1.0f, 3.0f);
  if (settings.color_bar && !snapshot_.triangles.empty()) {
    const auto [lo, hi] = color_range(settings);
    const float bar_w = 14.0f * scale, top = 0.18f * float(height), bottom = 0.82f * float(height);
    const float x1 = float(width) - 80.0f * scale, x0 = x1 - bar_w;
    const float frame[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    add_quad(quads, x0 - 1, top - 1, x1 + 1, bottom + 1, frame);
    add_quad(quads, x0, top, x1, bottom, white, 1.0f, 0.0f, true);
    for (int k = 0; k <= 4; ++k) {
      const float y = bottom - (bottom - top) * float(k) / 4.0f;
      add_quad(quads, x1, y - 0.5f * scale, x1 + 4.0f * scale, y + 0.5f * scale, white);
      add_text(format_value(lo + (hi - lo) * float(k) / 4.0f, hi - lo), x1 + 6.0f * scale,
               y - 3.5f * scale, scale);
    }
    // The physical range marks the homogeneous state's value itself.
    float mark = settings.bar_mark;
    std::string mark_label = settings.bar_mark_label;
    if (settings.physical_range) {
      const PhysicalRange r = physical_range(snapshot_, settings.field);
      mark = r.mark;
      mark_label = r.label;
    }
    if (std::isfinite(mark) && mark >= lo && mark <= hi) {
      // A longer tick across the bar and its name to the left of it.
      const float y = bottom - (bottom - top) * (mark - lo) / (hi - lo);
      add_quad(quads, x0 - 6.0f * scale, y - 1.0f * scale, x1 + 4.0f * scale, y + 1.0f * scale,
               white);
      const float w = 6.0f * scale * float(mark_label.size());
      add_text(mark_label, x0 - 9.0f * scale - w, y - 3.5f * scale, scale);
    }
    add_text(surface_field_label(settings.field), x0 - 60.0f * scale, top - 20.0f * scale, scale);
  }
  if (settings.caption && !settings.caption_text.empty()) {
    // Smaller letters where the line would not fit the view's width.
    float w = 0.0f;
    for (const PixelRect& r : text_rects(settings.caption_text, 0, 0, 1)) w = std::max(w, r.x1);
    const float s = w > 0.0f ? std::min(scale, (float(width) - 20.0f * scale) / w) : scale;
    add_text(settings.caption_text, 10.0f * scale, 10.0f * scale, std::max(s, 0.5f));
  } else if (settings.caption && !snapshot_.triangles.empty()) {
    add_text(caption_text(snapshot_), 10.0f * scale, 10.0f * scale, scale);
  }
  if (quads.empty()) return;
  gl_.Disable(GL_DEPTH_TEST);
  gl_.UseProgram(overlay_program_);
  gl_.Uniform2f(gl_.GetUniformLocation(overlay_program_, "u_viewport"), float(width),
                float(height));
  gl_.Uniform1i(gl_.GetUniformLocation(overlay_program_, "u_colormap"), 0);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, colormap_texture_);
  gl_.BindVertexArray(overlay_vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(quads.size() * sizeof(OverlayVertex)), quads.data(),
                 GL_STREAM_DRAW);
  gl_.DrawArrays(GL_TRIANGLES, 0, GLsizei(quads.size()));
  gl_.Enable(GL_DEPTH_TEST);
}

std::vector<std::uint8_t> SurfaceRenderer::read_pixels(int width, int height) const {
  return read_pixels(0, 0, width, height);
}

std::vector<std::uint8_t> SurfaceRenderer::read_pixels(int x, int y0, int width, int height) const {
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4), row(std::size_t(width) * 4);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(x, y0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL's rows run bottom-up; images run top-down.
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = &rgba[std::size_t(y) * width * 4];
    std::uint8_t* b = &rgba[std::size_t(height - 1 - y) * width * 4];
    std::memcpy(row.data(), a, row.size());
    std::memcpy(a, b, row.size());
    std::memcpy(b, row.data(), row.size());
  }
  return rgba;
}

}  // namespace sulci
