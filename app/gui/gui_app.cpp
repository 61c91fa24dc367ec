#include "app/gui/gui_app.h"

// GL declarations come from glcorearb.h through the renderer, never from GLFW.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/gui/frame_pacing.h"
#include "app/gui/gui_script.h"
#include "app/gui/message_log.h"
#include "app/gui/paper_presets.h"
#include "app/gui/protocol_panel.h"
#include "app/gui/sim_worker.h"
#include "app/gui/view_figures.h"
#include "app/gui/widgets.h"
#include "app/movie_command.h"
#include "common/atomic_file.h"
#include "common/png_image.h"
#include "render/surface_renderer.h"
#include "render/view_annotations.h"

namespace sulci {

namespace {

void* glfw_proc(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

// Whether ffmpeg is on the PATH (sulci movie runs it by name).
bool movie_tool_available() {
  const char* path = std::getenv("PATH");
  const std::string p = path ? path : "";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? end : end - start);
    if (!dir.empty() && std::filesystem::exists(dir + "/ffmpeg")) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

// The window draws at most this many frames a second (the frame-rate
// benchmark excepted), so that drawing leaves the cores to the simulation.

// The lambda slider's range; the script and the arrow keys keep to it.
constexpr double kLambdaLo = 0.3, kLambdaHi = 1.0;

// A movie made from the recorded frames on a thread of its own, so the
// window goes on drawing while ffmpeg encodes.
struct MovieJob {
  std::thread thread;
  std::atomic<bool> done{false};
  int result = 0;
  std::string path;
  bool running() const { return thread.joinable(); }
};

// Everything the window's panels share, so each section is one function.
struct GuiState {
  GLFWwindow* window = nullptr;
  SimulationWorker* worker = nullptr;
  SurfaceRenderer* renderer = nullptr;
  std::vector<Preset> presets;
  float ui_scale = 1.0f;  ///< the monitor's content scale times --font-scale
  bool presentation = false;
  ImFont* font_normal = nullptr;
  ImFont* font_large = nullptr;
  // What the controls edit; the worker gets it through commands.
  Scenario edit;
  bool isotropic = true, confirm_restart = false, open_mold = false;
  float strain_ratio = 1.0f;
  std::int64_t seed = 0;
  // The view.
  RenderSettings settings;
  ColorRangeMode range_mode = ColorRangeMode::kPhysical;
  float manual_lo = 0.0f, manual_hi = 1.0f;
  CameraPreset preset = CameraPreset::kOblique;
  OrbitCamera camera;
  bool framed = false;
  int fbw = 1, fbh = 1;                    ///< framebuffer
  int view_x = 0, view_w = 1, view_h = 1;  ///< the 3-D view beside the panel, framebuffer pixels
  float panel_w = 0.0f;                    ///< in ImGui (window) coordinates
  int framed_w = 0, framed_h = 0;          ///< the view size the camera was framed for
  // The stretch last asked for, shown until a snapshot carries it.
  double asked_lx = -1.0;
  std::int64_t asked_serial = 0;
  std::int64_t wait_protocols_ended = -1, scenario_replaced = 0;
  // Export.
  char checkpoint_path[256] = "sulci_state.ckpt", scenario_path[256] = "sulci_scenario.json",
       record_dir[256] = "sulci_frames";
  bool recording = false;
  std::int64_t record_index = 0, recorded_now = 0, screenshot_index = 0;
  MovieJob movie;
  MessageLog log;
  bool take_screenshot = false;
  double fps = 0.0;
};

void push_stretch(GuiState& g, double lx, double ly) {
  g.worker->commands().push(SetStretch{lx, ly});
  g.asked_lx = lx;
  g.asked_serial = g.worker->snapshots().front().serial;
}

double ratio(const GuiState& g) {
  return g.isotropic ? 1.0 : double(g.strain_ratio);
}

void load_preset(GuiState& g, const Preset& p) {
  // The panel's controls edit the preset's own scenario: they show what it runs with.
  g.edit = p.scenario;
  g.worker->commands().push(ApplyScenario{g.edit});
  push_stretch(g, g.edit.load.lambda_x, g.edit.load.lambda_y);
  g.worker->commands().push(ResetSimulation{});
  g.isotropic = p.scenario.load.lambda_x == p.scenario.load.lambda_y;
  if (!g.isotropic && p.scenario.load.lambda_x != 1.0)
    g.strain_ratio = float((p.scenario.load.lambda_y - 1.0) / (p.scenario.load.lambda_x - 1.0));
  else if (!g.isotropic)
    g.strain_ratio = 0.0f;
  if (p.scenario.protocol.kind == ProtocolKind::kRamp ||
      p.scenario.protocol.kind == ProtocolKind::kCycle) {
    g.strain_ratio = float(p.scenario.protocol.strain_ratio);
    g.isotropic = g.strain_ratio == 1.0f;
  }
  g.seed = p.scenario.perturbation.seed;
  g.open_mold = p.scenario.protocol.kind == ProtocolKind::kMold;
  // The paper's experiments run their protocol from the fresh layer.
  if (p.scenario.protocol.kind != ProtocolKind::kSteps) {
    g.worker->commands().push(StartProtocol{g.edit});
    g.wait_protocols_ended = g.worker->snapshots().front().protocols_ended + 1;
  }
  g.framed = false;
  g.log.add(p.name + ": " + p.watch);
}

void save_frame(GuiState& g, const std::string& path, int x, int y, int w, int h,
                bool quiet = false) {
  try {
    write_png(path, {w, h, g.renderer->read_pixels(x, y, w, h)});
    if (!quiet) g.log.add("saved " + path);
  } catch (const std::exception& e) {
    g.log.add(std::string("error: ") + e.what());
  }
}

// --- Panel sections -------------------------------------------------------

void plain_line(const char* tooltip, const char* format, ...) IM_FMTARGS(2);
void plain_line(const char* tooltip, const char* format, ...) {
  va_list args;
  va_start(args, format);
  ImGui::TextV(format, args);
  va_end(args);
  tip(tooltip);
}

// The figures of the state in plain words; the technical names in tooltips.
void draw_status(GuiState& g, const GuiSnapshot& snap) {
  const Diagnostics& d = snap.diagnostics;
  plain_line("Simulation time steps taken, the simulation's speed and the window's frame rate",
             "Step %lld  (%.0f steps/s, %.0f fps)", static_cast<long long>(d.step),
             snap.steps_per_second, g.fps);
  plain_line(
      "U/U_ref: the elastic energy over that of the flat (homogeneous) layer at the same "
      "stretch; below 1 once sulci relieve the compression",
      "Energy: %.4f of the flat layer's", d.energy_ref != 0 ? d.energy / d.energy_ref : 0.0);
  plain_line(
      "Sulci found from self-contact: I = a fold line without junction, Y = three arms "
      "meeting at a junction, network = junctions joined into loops",
      "Sulci: %d I-shaped, %d Y-shaped, %d network%s", d.sulci.I, d.sulci.Y, d.sulci.networks,
      d.sulci.networks == 1 ? "" : "s");
  plain_line(
      "Residual: the largest unbalanced nodal force (mu a^2); kinetic: the nodes' kinetic "
      "energy (mu a^3). Both near 0 when the layer has settled",
      "Still moving: force %.2g, motion %.2g", d.residual, d.kinetic);
  plain_line(
      "Contacts: surface nodes pressed against the opposite side of a fold; inverted: "
      "elements turned inside out (should stay 0)",
      "Folds touching at %lld points, %lld elements inverted", static_cast<long long>(d.contacts),
      static_cast<long long>(d.inverted));
  plain_line(
      "dt: the time step; recoveries: steps that went wrong numerically and were undone "
      "with a halved time step",
      "Time step %.3g, %lld step%s undone", d.dt, static_cast<long long>(d.recoveries),
      d.recoveries == 1 ? "" : "s");
}

void draw_presets(GuiState& g) {
  if (!ImGui::CollapsingHeader("Presets: the paper's experiments")) return;
  for (const Preset& p : g.presets) {
    if (ImGui::Button(p.name.c_str())) load_preset(g, p);
    tip(p.watch.c_str());
  }
}

void draw_simulation(GuiState& g) {
  if (!ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) return;
  SimulationWorker& w = *g.worker;
  if (ImGui::Button(w.paused ? "Run" : "Pause")) w.paused = !w.paused;
  tip("Pause or run the simulation (space)");
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    w.paused = true;
    w.single_steps += 1;
  }
  tip("Pause and advance one time step");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) w.commands().push(ResetSimulation{});
  tip("Start again from the flat layer with its small random bumps (R)");
  int seed_i = int(g.seed);
  ImGui::SetNextItemWidth(120 * g.ui_scale);
  if (ImGui::InputInt("seed", &seed_i)) g.seed = std::clamp(seed_i, 0, 1 << 30);
  tip("Seed of the random surface bumps that start the folding");
  ImGui::SameLine();
  if (ImGui::Button("New bumps")) w.commands().push(ResetSimulation{g.seed});
  tip("Restart from the flat layer with new random bumps of this seed (re-perturb)");
}

void draw_load_material(GuiState& g, double shown_lx) {
  if (!ImGui::CollapsingHeader("Compression and material", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool changed = ImGui::Checkbox("same in x and y", &g.isotropic);
  tip("Isotropic: lambda_x = lambda_y; otherwise lambda_y follows from the strain ratio "
      "eps_y/eps_x");
  float lx = float(shown_lx);
  changed |= ImGui::SliderFloat(g.isotropic ? "lambda" : "lambda_x", &lx, float(kLambdaLo),
                                float(kLambdaHi), "%.3f", ImGuiSliderFlags_AlwaysClamp);
  tip("Lateral stretch imposed by growth: 1 uncompressed, smaller is more squeezed (arrows: "
      "-/+ 0.005). Sulci appear below about 0.65; the Biot point is 0.666");
  if (!g.isotropic) {
    changed |= ImGui::SliderFloat("eps_y/eps_x", &g.strain_ratio, 0.0f, 1.0f, "%.2f",
                                  ImGuiSliderFlags_AlwaysClamp);
    tip("Strain ratio: 0 plane strain (stripes), 1 isotropic");
  }
  if (changed) push_stretch(g, lx, g.isotropic ? lx : 1.0 + double(g.strain_ratio) * (lx - 1.0));
  // One slider per live parameter; a change is sent to the simulation at once.
  auto parameter = [&](const char* label, double& value, float lo, float hi, const char* format,
                       ImGuiSliderFlags flags, const char* help) {
    float v = float(value);
    const bool moved =
        ImGui::SliderFloat(label, &v, lo, hi, format, flags | ImGuiSliderFlags_AlwaysClamp);
    if (moved) value = v;
    tip(help);
    return moved;
  };
  bool material =
      parameter("K / mu", g.edit.material.K, 1.0f, 100.0f, "%.1f", ImGuiSliderFlags_Logarithmic,
                "Bulk modulus over shear modulus: 30 nearly incompressible (rubber, tissue), 2 a "
                "compressible foam");
  bool dynamics =
      parameter("damping gamma", g.edit.dynamics.gamma, 0.0f, 5.0f, "%.2f", 0,
                "Damping of nodal velocities, in units of node mass per unit time (paper: 1)");
  material |= parameter("viscosity eta", g.edit.material.eta, 0.0f, 2.0f, "%.2f", 0,
                        "Elemental viscosity of sigma_eta = eta D (paper: not given; 0)");
  dynamics |= parameter("dt factor", g.edit.dynamics.dt_factor, 0.05f, 2.0f, "%.2f", 0,
                        "Time step in units of the supplement's 0.1 a / sqrt(K)");
  if (material) g.worker->commands().push(SetMaterial{g.edit.material});
  if (dynamics) g.worker->commands().push(SetDynamics{g.edit.dynamics});
}

void draw_display(GuiState& g) {
  if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
  RenderSettings& s = g.settings;
  const char* fields[] = {"compressive stress", "height", "energy density", "self-contact"};
  int field = int(s.field);
  if (ImGui::Combo("colour", &field, fields, 4)) s.field = SurfaceField(field);
  tip("Field that colours the surface (the paper's Fig. 1 uses the largest compressive stress)");
  const char* ranges[] = {"fixed: 0 to 2 x flat layer", "2nd-98th percentile", "manual"};
  int range = int(g.range_mode);
  if (ImGui::Combo("colour range", &range, ranges, 3)) g.range_mode = ColorRangeMode(range);
  tip("Fixed: stress and energy from 0 to twice the flat (homogeneous) layer's value at this "
      "stretch, marked 'flat' on the bar, so every frame reads the same (height: +-1/4 of the "
      "thickness). Percentile: stretched over the values on the surface now; exaggerates tiny "
      "differences on a flat layer");
  if (g.range_mode == ColorRangeMode::kManual) {
    ImGui::InputFloat("low", &g.manual_lo);
    tip("Value at the bottom of the colour bar");
    ImGui::InputFloat("high", &g.manual_hi);
    tip("Value at the top of the colour bar");
    if (!(g.manual_hi > g.manual_lo)) g.manual_hi = g.manual_lo + 1.0f;
  }
  ImGui::Checkbox("caption", &s.caption);
  tip("Step, lambda, U/U_ref and the I and Y counts in the view's top-left corner, also in "
      "screenshots and recorded frames");
  ImGui::SameLine();
  bool smooth = s.samples > 1;
  if (ImGui::Checkbox("smooth edges", &smooth)) s.samples = smooth ? 4 : 0;
  tip("4x multisampling: nicer edges, but software OpenGL drops below 30 frames per second");
  bool reframe = ImGui::Checkbox("tile 2 x 2", &s.tile);
  tip("Draw the periodic cell four times so the pattern reads as continuous");
  ImGui::SameLine();
  reframe |= ImGui::Checkbox("cut sides", &s.sides);
  tip("Draw the block's four cut side faces and its base, as in the paper's Fig. 1, so the "
      "depth of each sulcus shows in the cut");
  if (ImGui::Button("Oblique view")) {
    g.preset = CameraPreset::kOblique;
    reframe = true;
  }
  tip("Look down at the layer from the side, as in the paper's Fig. 1");
  ImGui::SameLine();
  if (ImGui::Button("Top view")) {
    g.preset = CameraPreset::kTop;
    reframe = true;
  }
  tip("Look straight down");
  if (reframe) g.framed = false;
  if (ImGui::Checkbox("presentation mode", &g.presentation)) g.framed = false;
  tip("Large letters and a wider panel for a projector (--presentation; --font-scale sets the "
      "size of the letters)");
}

void draw_mesh(GuiState& g) {
  if (!ImGui::CollapsingHeader("Mesh")) return;
  int n[3] = {int(g.edit.mesh.nx), int(g.edit.mesh.ny), int(g.edit.mesh.nz)};
  ImGui::InputInt3("nx ny nz", n);
  tip("Nodes along x and y (even, 4 to 512, periodic) and through the thickness (2 to 64); "
      "changing them restarts");
  g.edit.mesh.nx = std::clamp(n[0], 4, 512);
  g.edit.mesh.ny = std::clamp(n[1], 4, 512);
  g.edit.mesh.nz = std::clamp(n[2], 2, 64);
  if (ImGui::Button("Restart with this mesh")) g.confirm_restart = true;
  tip("Rebuild the layer with the mesh above (asks first)");
  if (g.confirm_restart) {
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "Discard the current state?");
    if (ImGui::Button("Yes, restart")) {
      g.worker->commands().push(ApplyScenario{g.edit});
      g.confirm_restart = false;
      g.framed = false;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) g.confirm_restart = false;
  }
}

void start_recording(GuiState& g) {
  std::error_code ec;
  std::filesystem::create_directories(std::string(g.record_dir) + "/frames", ec);
  if (ec) {
    g.log.add("error: cannot create " + std::string(g.record_dir) + "/frames: " + ec.message());
    g.recording = false;
    return;
  }
  g.recording = true;
  g.recorded_now = 0;
}

void stop_recording(GuiState& g) {
  if (!g.recording) return;
  g.recording = false;
  g.log.set_status("record", "");
  g.log.add("recorded " + std::to_string(g.recorded_now) + " frames into " +
            std::string(g.record_dir) + "/frames/");
}

void start_movie(GuiState& g) {
  if (g.movie.running()) return;
  const std::string dir = g.record_dir;
  if (!std::filesystem::exists(dir + "/frames/frame_000000.png")) {
    g.log.add("error: no frames to make a movie of: record frames first (Export, record frames)");
    return;
  }
  if (!movie_tool_available()) {
    g.log.add(
        "error: making a movie needs ffmpeg, which is not installed: sudo apt-get install "
        "-y ffmpeg (the frames stay in " +
        dir + "/frames/)");
    return;
  }
  g.movie.path = dir + "/movie.mp4";
  g.movie.done = false;
  g.log.set_status("movie", "Making the movie " + g.movie.path + " ...");
  g.movie.thread = std::thread([&job = g.movie, dir] {
    job.result = movie_command(dir, job.path, 30);
    job.done = true;
  });
}

void finish_movie(GuiState& g) {
  if (!g.movie.running() || !g.movie.done) return;
  g.movie.thread.join();
  g.log.set_status("movie", "");
  if (g.movie.result == 0)
    g.log.add("movie written: " + g.movie.path);
  else
    g.log.add("error: ffmpeg could not make " + g.movie.path + " (exit code " +
              std::to_string(g.movie.result) + "; see the terminal)");
}

void draw_export(GuiState& g) {
  if (!ImGui::CollapsingHeader("Export")) return;
  if (ImGui::Button("Screenshot (S)")) g.take_screenshot = true;
  tip("Save the window as sulci_screenshot_NNN.png in the working folder");
  ImGui::InputText("frames folder", g.record_dir, sizeof g.record_dir);
  tip("Folder for recorded frames (frames/frame_NNNNNN.png, as sulci run --frames)");
  bool recording = g.recording;
  if (ImGui::Checkbox("record frames", &recording)) {
    if (recording)
      start_recording(g);
    else
      stop_recording(g);
  }
  tip("Write one picture of the 3-D view (without the panel, with the caption) per simulation "
      "update");
  if (!g.recording) {
    ImGui::SameLine();
    ImGui::BeginDisabled(g.movie.running());
    if (ImGui::Button("Make movie")) start_movie(g);
    ImGui::EndDisabled();
    tip("Encode the recorded frames as frames folder/movie.mp4 at 30 frames per second (sulci "
        "movie; needs ffmpeg)");
  }
  ImGui::InputText("checkpoint", g.checkpoint_path, sizeof g.checkpoint_path);
  tip("Path of the checkpoint to save or load");
  if (ImGui::Button("Save checkpoint"))
    g.worker->commands().push(SaveCheckpoint{g.checkpoint_path});
  tip("Write the whole state; sulci render and sulci resume read it");
  ImGui::SameLine();
  if (ImGui::Button("Load checkpoint")) {
    g.worker->commands().push(LoadCheckpoint{g.checkpoint_path});
    g.framed = false;
  }
  tip("Replace the current state with a saved one");
  ImGui::InputText("scenario file", g.scenario_path, sizeof g.scenario_path);
  tip("Path of the scenario JSON to write");
  if (ImGui::Button("Save scenario")) g.worker->commands().push(SaveScenario{g.scenario_path});
  tip("Write the current parameters as JSON, to repeat the run with sulci run");
}

void draw_plots(GuiState& g, const GuiSnapshot& snap) {
  if (!ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) return;
  std::vector<std::pair<float, float>> vs_time, vs_lambda;
  for (const auto& h : snap.history) {
    vs_time.push_back({float(h.time), float(h.energy_ratio)});
    vs_lambda.push_back({float(h.lambda), float(h.energy_ratio)});
  }
  xy_plot("Energy over time", {"time t (a sqrt(m/(mu a)))", "U/U_ref"}, vs_time, 90 * g.ui_scale);
  tip("U/U_ref: the elastic energy over the flat layer's at the same stretch");
  xy_plot("Energy against compression",
          {"lambda (geometric mean of lambda_x, lambda_y)", "U/U_ref"}, vs_lambda, 90 * g.ui_scale);
}

// --- The script ------------------------------------------------------------

void write_report(GuiState& g, const GuiSnapshot& snap, const std::string& path, double shown_lx) {
  nlohmann::json j;
  j["caption"] = g.settings.caption ? caption_text(snap.surface) : "";
  j["messages"] = g.log.all_lines();
  j["errors"] = g.log.errors().size();
  j["status_lines"] = g.log.status_lines();
  const auto [lo, hi] = g.renderer->color_range(g.settings);
  j["color_range"] = {lo, hi};
  j["range_mode"] = g.range_mode == ColorRangeMode::kPhysical     ? "physical"
                    : g.range_mode == ColorRangeMode::kPercentile ? "percentile"
                                                                  : "manual";
  const float mark = g.settings.physical_range ? physical_range(snap.surface, g.settings.field).mark
                                               : g.settings.bar_mark;
  j["bar_mark"] = std::isfinite(mark) ? nlohmann::json(mark) : nlohmann::json(nullptr);
  const SulcusCounts& c = snap.diagnostics.sulci;
  j["sulci"] = {{"step", snap.diagnostics.step},
                {"I", c.I},
                {"Y", c.Y},
                {"networks", c.networks},
                {"junctions", c.junctions}};
  j["window"] = {g.fbw, g.fbh};
  j["view"] = {g.view_x, 0, g.view_w, g.view_h};
  j["presentation"] = g.presentation;
  j["font_size"] = (g.presentation ? g.font_large : g.font_normal)->FontSize;
  j["panel_width"] = g.panel_w;
  j["recording"] = g.recording;
  const ProtocolSpec& p = g.edit.protocol;
  const MoldSpec& m = g.edit.mold;
  j["controls"] = {{"lambda", shown_lx},
                   {"isotropic", g.isotropic},
                   {"strain_ratio", g.strain_ratio},
                   {"K", g.edit.material.K},
                   {"target", p.target},
                   {"increment", p.increment},
                   {"tolerance", p.tolerance},
                   {"max_steps", p.max_steps},
                   {"turn", p.turn},
                   {"mold_pattern", m.pattern == MoldPattern::kSquare ? "square" : "hex"},
                   {"mold_spacing", m.spacing},
                   {"mold_depth", m.depth},
                   {"mold_width", m.width},
                   {"mold_arm", m.arm},
                   {"mold_stiffness", m.stiffness}};
  j["protocol_running"] = snap.protocol_running;
  j["mold_pressed"] = snap.mold_pressed;
  try {
    write_file_atomically(path, j.dump(2) + "\n");
  } catch (const std::exception& e) {
    g.log.add(std::string("error: ") + e.what());
  }
}

// One command at a time, waits included; the player keeps its place.
struct ScriptPlayer {
  std::vector<ScriptStep> steps;
  std::size_t pos = 0;
  std::int64_t wait_until_step = -1, wait_frames = 0;
  /// After a preset: the commands its snapshot must show applied.
  std::int64_t wait_applied = -1;

  void play(GuiState& g, const GuiSnapshot& snap, double shown_lx) {
    const Diagnostics& d = snap.diagnostics;
    using V = ScriptVerb;
    // A preset builds a new layer, which can take longer than any number of
    // frames: what follows it sees the preset's own state.
    if (snap.commands_applied < wait_applied) return;
    wait_applied = -1;
    while (pos < steps.size()) {
      const ScriptStep& s = steps[pos];
      const double a = s.numbers.empty() ? 0.0 : s.numbers[0];
      switch (s.verb) {
        case V::kSteps:
          if (wait_until_step < 0) wait_until_step = d.step + std::llround(a);
          if (d.step < wait_until_step) return;
          wait_until_step = -1;
          break;
        case V::kFrames:
          if (wait_frames == 0) wait_frames = std::llround(a) + 1;
          if (--wait_frames > 0) return;
          break;
        case V::kReach:
          // Until the layer's lambda_x is within 0.001 of L (a protocol on the way).
          if (std::abs(d.lambda_x - a) > 1e-3) return;
          break;
        case V::kLambda:
        case V::kLambdas:
          // The parser keeps these within the slider's range.
          push_stretch(g, a, s.numbers.back());
          // The panel's switch and strain ratio show what was asked for.
          g.isotropic = s.verb == V::kLambda || a == s.numbers.back();
          if (!g.isotropic && a != 1.0)
            g.strain_ratio = float((s.numbers.back() - 1.0) / (a - 1.0));
          break;
        case V::kPreset: {
          const auto k = static_cast<std::size_t>(std::llround(a));
          if (k < g.presets.size()) {
            load_preset(g, g.presets[k]);
            wait_applied = g.worker->commands().pushed();
            ++pos;
            return;
          }
          g.log.add("error: no preset " + std::to_string(k) + ": there are " +
                    std::to_string(g.presets.size()) + ", numbered 0 to " +
                    std::to_string(int(g.presets.size()) - 1));
          break;
        }
        case V::kField:
          parse_surface_field(s.word, &g.settings.field);
          break;
        case V::kView:
          parse_camera_preset(s.word, &g.preset);
          g.framed = false;
          break;
        case V::kTile:
          g.settings.tile = s.on();
          g.framed = false;
          break;
        case V::kRange:
          g.range_mode =
              s.word == "physical" ? ColorRangeMode::kPhysical : ColorRangeMode::kPercentile;
          break;
        case V::kCaption:
          g.settings.caption = s.on();
          break;
        case V::kPresentation:
          g.presentation = s.on();
          g.framed = false;
          break;
        case V::kRecord:
          if (s.word == "off") {
            stop_recording(g);
          } else {
            std::snprintf(g.record_dir, sizeof g.record_dir, "%s", s.word.c_str());
            start_recording(g);
          }
          break;
        case V::kMovie:
          start_movie(g);
          break;
        case V::kDismiss:
          g.log.dismiss_all_errors();
          break;
        case V::kReport:
          write_report(g, snap, s.word, shown_lx);
          break;
        case V::kRamp:
        case V::kCycle: {
          // ramp TARGET [INCREMENT]; cycle TURN TARGET: start now, go on at once.
          if (s.verb == V::kRamp) {
            g.edit.protocol.target = a;
            if (s.numbers.size() > 1) g.edit.protocol.increment = s.numbers[1];
          } else {
            g.edit.protocol.turn = a;
            g.edit.protocol.target = s.numbers[1];
          }
          const ProtocolKind kind = s.verb == V::kRamp ? ProtocolKind::kRamp : ProtocolKind::kCycle;
          g.worker->commands().push(StartProtocol{protocol_scenario(g.edit, kind, ratio(g))});
          g.wait_protocols_ended = snap.protocols_ended + 1;
          break;
        }
        case V::kRelax:
          if (!s.numbers.empty()) g.edit.protocol.tolerance = a;
          g.worker->commands().push(StartProtocol{newton_relax_scenario(g.edit, ratio(g))});
          g.wait_protocols_ended = snap.protocols_ended + 1;
          break;
        case V::kMold:
          // Only the pattern and spacing change: the scenario's ridge width,
          // arm and stiffness stay.
          if (!s.numbers.empty()) g.edit.mold.spacing = a;
          g.edit.mold.pattern = s.word == "square" ? MoldPattern::kSquare : MoldPattern::kHex;
          g.worker->commands().push(PressMold{g.edit.mold});
          break;
        case V::kRelease:
          g.worker->commands().push(ReleaseMold{});
          break;
        case V::kWait:
          // Until the protocol the script started last has ended.
          if (snap.protocols_ended < g.wait_protocols_ended) return;
          break;
        case V::kPause:
          g.worker->paused = true;
          break;
        case V::kRun:
          g.worker->paused = false;
          break;
        case V::kScreenshot:
          save_frame(g, s.word, 0, 0, g.fbw, g.fbh);
          break;
        case V::kSave:
          g.worker->commands().push(SaveCheckpoint{s.word});
          break;
        case V::kScenario:
          g.worker->commands().push(SaveScenario{s.word});
          break;
        case V::kQuit:
          // A movie being encoded finishes first.
          if (g.movie.running()) return;
          glfwSetWindowShouldClose(g.window, GLFW_TRUE);
          break;
      }
      ++pos;
    }
  }
};

// Mouse on the view orbits and zooms; keys: space pause, S screenshot,
// R reset, arrows lambda.
void handle_input(GuiState& g, const ImGuiIO& io, double shown_lx) {
  // Camera: drag to orbit, wheel to zoom, when the mouse is not on the panel.
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDown(0)) g.camera.orbit(-0.3f * io.MouseDelta.x, 0.3f * io.MouseDelta.y);
    if (io.MouseWheel != 0) g.camera.zoom(std::pow(0.9f, io.MouseWheel));
  }
  // Keyboard: space pause, S screenshot, R reset, arrows lambda.
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) g.worker->paused = !g.worker->paused;
    if (ImGui::IsKeyPressed(GLFW_KEY_S)) g.take_screenshot = true;
    if (ImGui::IsKeyPressed(GLFW_KEY_R)) g.worker->commands().push(ResetSimulation{});
    const int dir = ImGui::IsKeyPressed(GLFW_KEY_RIGHT)  ? 1
                    : ImGui::IsKeyPressed(GLFW_KEY_LEFT) ? -1
                                                         : 0;
    if (dir) {
      const double lx = std::clamp(shown_lx + 0.005 * dir, kLambdaLo, kLambdaHi);
      push_stretch(g, lx, g.isotropic ? lx : 1.0 + g.strain_ratio * (lx - 1.0));
    }
  }
}

// The panel: a fixed column on the left, its controls scrolling above a
// message area that is always in view.
void draw_panel(GuiState& g, const ImGuiIO& io, const GuiSnapshot& snap, double shown_lx) {
  const float display_w = io.DisplaySize.x, display_h = io.DisplaySize.y;
  const float font = ImGui::GetFontSize();
  g.panel_w = std::min(std::round(font * (g.presentation ? 24.0f : 27.0f)),
                       std::round(display_w * (g.presentation ? 0.45f : 0.38f)));
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(g.panel_w, display_h), ImGuiCond_Always);
  ImGui::Begin("Sulci", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  draw_status(g, snap);
  ImGui::Separator();
  const float messages_h =
      std::max(6.5f * ImGui::GetTextLineHeightWithSpacing(), 0.24f * display_h);
  ImGui::BeginChild("controls", ImVec2(0, -messages_h), false);
  draw_presets(g);
  draw_simulation(g);
  draw_load_material(g, shown_lx);
  draw_protocol_panel(snap, g.edit, ratio(g), *g.worker, g.ui_scale, g.open_mold);
  g.open_mold = false;
  draw_display(g);
  draw_mesh(g);
  draw_export(g);
  draw_plots(g, snap);
  ImGui::EndChild();
  ImGui::Separator();
  ImGui::TextDisabled("Messages");
  ImGui::BeginChild("messages", ImVec2(0, 0), false);
  draw_message_log(g.log);
  ImGui::EndChild();
  ImGui::End();
  ImGui::PopFont();
}

// The 3-D view is the framebuffer right of the panel; the camera frames the
// whole layer in it when asked to or when its size changed.
void place_view(GuiState& g, const ImGuiIO& io, const GuiSnapshot& snap) {
  const float display_w = io.DisplaySize.x;
  const float to_fb = display_w > 0 ? float(g.fbw) / display_w : 1.0f;
  g.view_x = std::min(g.fbw - 1, int(std::round(g.panel_w * to_fb)));
  g.view_w = std::max(1, g.fbw - g.view_x);
  g.view_h = g.fbh;
  g.settings.origin_x = g.view_x;
  g.settings.origin_y = 0;
  // A resized window or panel frames the layer again in the new view.
  if (g.view_w != g.framed_w || g.view_h != g.framed_h) g.framed = false;
  if (!g.framed && snap.serial > 0) {
    const float tiles = g.settings.tile ? 2.0f : 1.0f;
    const float w = tiles * snap.surface.box_x, dd = tiles * snap.surface.box_y,
                z = snap.surface.mean_height;
    // Room for the colour bar on the right and the caption on top
    // (the renderer's overlay sizes, as fractions of the view).
    const float s = std::clamp(float(g.view_h) / 360.0f, 1.0f, 3.0f);
    ViewMargins margins;
    margins.right = std::min(0.4f, 140.0f * s / float(g.view_w));
    margins.top = std::min(0.3f, 26.0f * s / float(g.view_h));
    g.camera = fit_layer(OrbitCamera::framing(g.preset, w, dd, z), w, dd, z,
                         float(g.view_w) / float(g.view_h), margins);
    g.framed = true;
    g.framed_w = g.view_w;
    g.framed_h = g.view_h;
  }
}

// --- Window set-up -----------------------------------------------------------

// The requested size, or the primary monitor's work area (at most 1920 x 1200).
void window_size(const GuiOptions& o, int* w, int* h) {
  int sw = 1280, sh = 720;
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
    int x = 0, y = 0, ww = 0, wh = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &ww, &wh);
    if (ww <= 0 || wh <= 0)
      if (const GLFWvidmode* mode = glfwGetVideoMode(monitor)) {
        ww = mode->width;
        wh = mode->height;
      }
    if (ww > 0 && wh > 0) {
      sw = std::min(ww, 1920);
      sh = std::min(wh, 1200);
    }
  }
  *w = o.width > 0 ? o.width : std::max(320, sw);
  *h = o.height > 0 ? o.height : std::max(240, sh);
}

// DejaVu Sans where Debian's fonts-dejavu-core put it; ImGui's own font otherwise.
ImFont* load_font(ImGuiIO& io, float pixels) {
  const char* path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::filesystem::exists(path))
    if (ImFont* f = io.Fonts->AddFontFromFileTTF(path, pixels)) return f;
  ImFontConfig config;
  config.SizePixels = std::round(pixels * 13.0f / 15.0f);
  return io.Fonts->AddFontDefault(&config);
}

// What the frame just drawn saw of the person at the window (frame_pacing.h).
FrameActivity activity(const ImGuiIO& io, const GuiState& g) {
  FrameActivity a;
  a.input = io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 ||
            io.MouseWheelH != 0 || ImGui::IsAnyMouseDown() || ImGui::IsAnyItemActive() ||
            !io.InputQueueCharacters.empty();
  for (const bool down : io.KeysDown) a.input = a.input || down;
  a.must_be_busy = g.recording;
  return a;
}

}  // namespace

int run_gui(const GuiOptions& o) {
  const auto launch = std::chrono::steady_clock::now();
  bool first_sulcus_said = false;  // --benchmark-sulci's first line is printed
  Scenario scenario = interactive_scenario();
  try {
    if (!o.scenario_path.empty()) scenario = load_scenario_file(o.scenario_path);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "sulci: %s\n", e.what());
    return 2;
  }
  ScriptPlayer script;
  std::string error;
  if (!parse_gui_script(o.script, &script.steps, &error)) {
    std::fprintf(stderr, "sulci: %s\n", error.c_str());
    return 2;
  }
  if ((o.width != 0 && (o.width < 320 || o.width > 8192)) ||
      (o.height != 0 && (o.height < 240 || o.height > 8192))) {
    std::fprintf(stderr,
                 "sulci: --window-width %d, --window-height %d is invalid: allowed 320 x 240 to "
                 "8192 x 8192\n",
                 o.width, o.height);
    return 2;
  }
  if (!(o.font_scale >= 0.5 && o.font_scale <= 4.0)) {
    std::fprintf(stderr, "sulci: --font-scale %g is invalid: allowed 0.5 to 4\n", o.font_scale);
    return 2;
  }
  glfwSetErrorCallback(
      [](int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); });
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "sulci: no display for the window (GLFW could not start). Headless use: sulci "
                 "run, sulci render; "
                 "see sulci --help\n");
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  int width = 0, height = 0;
  window_size(o, &width, &height);
  GLFWwindow* window = glfwCreateWindow(
      width, height, "Sulci: surface sulci in squeezed soft solids", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "sulci: could not open an OpenGL 3.3 window\n");
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(
      o.benchmark_seconds > 0 || o.benchmark_sulci_seconds > 0 || !script.steps.empty() ? 0 : 1);
  GlApi gl;
  if (!load_gl_api(gl, glfw_proc, &error)) {
    std::fprintf(stderr, "sulci: the window's OpenGL lacks %s\n", error.c_str());
    return 2;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  float xscale = 1, yscale = 1;
  glfwGetWindowContentScale(window, &xscale, &yscale);
  GuiState g;
  g.window = window;
  g.ui_scale = std::max(1.0f, xscale) * float(o.font_scale);
  g.presentation = o.presentation;
  // Two sizes of one font: the presentation mode switches between them.
  g.font_normal = load_font(io, std::round(15.0f * g.ui_scale));
  g.font_large = load_font(io, std::round(24.0f * g.ui_scale));
  ImGui::GetStyle().ScaleAllSizes(g.ui_scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int exit_code = 0;
  {
    std::unique_ptr<SurfaceRenderer> renderer;
    std::unique_ptr<SimulationWorker> worker;
    try {
      renderer = std::make_unique<SurfaceRenderer>(gl);
      const int sim_threads =
          o.threads > 0 ? o.threads : std::max(1, int(std::thread::hardware_concurrency()) - 1);
      worker = std::make_unique<SimulationWorker>(scenario);
      worker->set_threads(sim_threads);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sulci: %s\n", e.what());
      exit_code = 2;
    }
    g.worker = worker.get();
    g.renderer = renderer.get();
    std::string preset_error;
    g.presets = teaching_presets(interactive_scenario(), &preset_error);
    if (!preset_error.empty()) g.log.add("error: " + preset_error);
    g.settings.caption = true;
    g.settings.samples = 0;  // software GL (Xvfb, llvmpipe) cannot afford multisampling at 30 fps
    g.edit = scenario;
    g.seed = scenario.perturbation.seed;
    // The protocol and mold controls edit `edit` itself; without a file they
    // start from the window's own settings.
    if (o.scenario_path.empty()) set_window_protocol_defaults(g.edit);
    if (g.edit.protocol.hold_steps == 0) g.edit.protocol.hold_steps = 4000;
    if (g.edit.mold.pattern == MoldPattern::kNone) g.edit.mold.pattern = MoldPattern::kHex;
    std::int64_t last_serial = 0, first_step = -1;
    int frames = 0;
    const auto start = std::chrono::steady_clock::now();
    auto fps_clock = start;
    int fps_frames = 0;
    FramePacer pacer;

    while (exit_code == 0 && !glfwWindowShouldClose(window)) {
      const auto frame_start = std::chrono::steady_clock::now();
      glfwPollEvents();
      const bool fresh = worker->snapshots().take();
      const GuiSnapshot& snap = worker->snapshots().front();
      if (fresh && snap.serial != last_serial) {
        renderer->set_surface(snap.surface);
        for (const auto& m : snap.messages) g.log.add(m);
        if (first_step < 0) first_step = snap.diagnostics.step;
      }
      finish_movie(g);
      glfwGetFramebufferSize(window, &g.fbw, &g.fbh);
      g.fbw = std::max(g.fbw, 1);
      g.fbh = std::max(g.fbh, 1);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      ImGui::PushFont(g.presentation ? g.font_large : g.font_normal);

      const Diagnostics& d = snap.diagnostics;
      // The state owns the stretch: show it, or what was just asked for.
      // Up to three snapshots of states from before the ask may still come
      // (one published, one being measured, one waiting for the figure thread).
      if (g.asked_lx >= 0.0 && snap.serial > g.asked_serial + 3) g.asked_lx = -1.0;
      const double shown_lx = g.asked_lx >= 0.0 ? g.asked_lx : d.lambda_x;
      handle_input(g, io, shown_lx);
      draw_panel(g, io, snap, shown_lx);
      // The window's scenario is its own; it takes the worker's only when the
      // worker replaced it (a loaded checkpoint).
      if (snap.scenario_replaced != g.scenario_replaced) {
        g.edit = snap.scenario;
        g.scenario_replaced = snap.scenario_replaced;
      }

      place_view(g, io, snap);
      choose_color_range(g.range_mode, g.manual_lo, g.manual_hi, g.settings);
      g.settings.caption_text = caption_text(snap.surface);
      renderer->draw(g.settings, g.camera, g.view_w, g.view_h);
      if (g.recording && fresh) {
        char name[64];
        std::snprintf(name, sizeof name, "/frames/frame_%06lld.png",
                      static_cast<long long>(g.record_index++));
        save_frame(g, g.record_dir + std::string(name), g.view_x, 0, g.view_w, g.view_h, true);
        ++g.recorded_now;
        g.log.set_status("record", "Recording: " + std::to_string(g.recorded_now) +
                                       " frames written to " + std::string(g.record_dir) +
                                       "/frames/");
      }
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (g.take_screenshot) {
        char name[64];
        std::snprintf(name, sizeof name, "sulci_screenshot_%03lld.png",
                      static_cast<long long>(g.screenshot_index++));
        save_frame(g, name, 0, 0, g.fbw, g.fbh);
        g.take_screenshot = false;
      }
      if (fresh) last_serial = snap.serial;

      script.play(g, snap, shown_lx);

      glfwSwapBuffers(window);
      ++frames;
      ++fps_frames;
      // Paced (frame_pacing.h): without a vsync (Xvfb, software GL) the
      // drawing would otherwise take a core from the simulation. Input wakes
      // the wait at once. The frame rate benchmark draws uncapped.
      if (o.benchmark_seconds <= 0) {
        const double started = std::chrono::duration<double>(frame_start - start).count();
        const double wait =
            started + pacer.interval(started, activity(io, g)) -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (wait > 0) glfwWaitEventsTimeout(wait);
      }
      const auto now = std::chrono::steady_clock::now();
      const double since = std::chrono::duration<double>(now - fps_clock).count();
      if (since > 0.5) {
        g.fps = fps_frames / since;
        fps_frames = 0;
        fps_clock = now;
      }
      // Time to the first sulcus and to a Y majority, from launch: what a
      // lecture's audience waits for.
      if (o.benchmark_sulci_seconds > 0) {
        const double seconds = std::chrono::duration<double>(now - launch).count();
        const int counted = d.sulci.I + d.sulci.Y + d.sulci.networks;
        const auto say = [&](const char* what) {
          std::printf(
              "sulci benchmark: %s %.2f s after launch, at step %lld (%d I, %d Y, %d networks; "
              "%d x %d x %d nodes, lambda %.3f)\n",
              what, seconds, static_cast<long long>(d.step), d.sulci.I, d.sulci.Y, d.sulci.networks,
              snap.surface.nx, snap.surface.ny, int(snap.scenario.mesh.nz), d.lambda_x);
          std::fflush(stdout);
        };
        if (counted > 0 && !first_sulcus_said) {
          say("first sulcus counted");
          first_sulcus_said = true;
        }
        if (d.sulci.Y > d.sulci.I) say("Y's outnumber I's");
        if (d.sulci.Y > d.sulci.I || seconds > o.benchmark_sulci_seconds) {
          if (seconds > o.benchmark_sulci_seconds)
            std::printf("sulci benchmark: %s within %.1f s of launch (step %lld)\n",
                        first_sulcus_said ? "no Y majority" : "no sulcus", seconds,
                        static_cast<long long>(d.step));
          glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
      }
      if (o.benchmark_seconds > 0 &&
          std::chrono::duration<double>(now - start).count() > o.benchmark_seconds) {
        const double seconds = std::chrono::duration<double>(now - start).count();
        std::printf(
            "sulci benchmark: %d frames in %.1f s = %.1f frames/s at %d x %d; simulation %.1f "
            "steps/s "
            "(%lld steps, %d x %d x %d nodes)\n",
            frames, seconds, frames / seconds, g.fbw, g.fbh,
            double(d.step - std::max<std::int64_t>(first_step, 0)) / seconds,
            static_cast<long long>(d.step - std::max<std::int64_t>(first_step, 0)), snap.surface.nx,
            snap.surface.ny, int(snap.scenario.mesh.nz));
        glfwSetWindowShouldClose(window, GLFW_TRUE);
      }
    }
    if (g.movie.running()) g.movie.thread.join();
    // The worker (and its thread) goes first, while the GL context still exists for the renderer.
    worker.reset();
    renderer.reset();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}

}  // namespace sulci
