#include "app/gui/gui_app.h"

// GL declarations come from glcorearb.h through the renderer, never from GLFW.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <thread>

#include "app/gui/gui_script.h"
#include "app/gui/paper_presets.h"
#include "app/gui/protocol_panel.h"
#include "app/gui/sim_worker.h"
#include "app/gui/widgets.h"
#include "common/atomic_file.h"
#include "common/png_image.h"
#include "render/surface_renderer.h"

namespace sulci {

namespace {

void* glfw_proc(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

// The scenario the window opens with: small enough to sulcify within seconds.
Scenario interactive_scenario() {
  Scenario s;
  s.mesh.nx = s.mesh.ny = 64;
  s.mesh.nz = 9;
  s.perturbation.amplitude = 1e-2;
  return s;
}

struct MessageLog {
  std::deque<std::string> lines;
  void add(const std::string& m) {
    lines.push_back(m);
    while (lines.size() > 8) lines.pop_front();
  }
};

}  // namespace

int run_gui(const GuiOptions& o) {
  const auto launch = std::chrono::steady_clock::now();
  Scenario scenario = interactive_scenario();
  try {
    if (!o.scenario_path.empty()) scenario = load_scenario_file(o.scenario_path);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "sulci: %s\n", e.what());
    return 2;
  }
  std::vector<ScriptStep> script;
  std::string error;
  if (!parse_gui_script(o.script, &script, &error)) {
    std::fprintf(stderr, "sulci: %s\n", error.c_str());
    return 2;
  }
  if (o.width < 320 || o.height < 240 || o.width > 8192 || o.height > 8192) {
    std::fprintf(stderr,
                 "sulci: --window-width %d, --window-height %d is invalid: allowed 320 x 240 to "
                 "8192 x 8192\n",
                 o.width, o.height);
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
  GLFWwindow* window = glfwCreateWindow(
      o.width, o.height, "Sulci: surface sulci in squeezed soft solids", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "sulci: could not open an OpenGL 3.3 window\n");
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(o.benchmark_seconds > 0 || o.benchmark_sulci_seconds > 0 || !script.empty() ? 0
                                                                                               : 1);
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
  const float ui_scale = std::max(1.0f, xscale);
  io.FontGlobalScale = ui_scale;
  ImGui::GetStyle().ScaleAllSizes(ui_scale);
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
    std::string preset_error;
    const std::vector<Preset> presets = teaching_presets(interactive_scenario(), &preset_error);
    RenderSettings settings;
    settings.caption = false;  // the panel shows the figures
    settings.samples = 0;      // software GL (Xvfb, llvmpipe) cannot afford multisampling at 30 fps
    CameraPreset preset = CameraPreset::kOblique;
    OrbitCamera camera;
    bool framed = false, isotropic = true, confirm_restart = false;
    Scenario edit = scenario;
    std::int64_t seed = scenario.perturbation.seed, first_step = -1;
    float strain_ratio = 1.0f;
    // The protocol and mold controls edit `edit` itself; without a file they
    // start from the window's own settings.
    if (o.scenario_path.empty()) set_window_protocol_defaults(edit);
    if (edit.protocol.hold_steps == 0) edit.protocol.hold_steps = 4000;
    if (edit.mold.pattern == MoldPattern::kNone) edit.mold.pattern = MoldPattern::kHex;
    std::int64_t scenario_replaced = 0;
    // The stretch last asked for, shown until a snapshot carries it.
    double asked_lx = -1.0;
    std::int64_t asked_serial = 0;
    std::int64_t wait_protocols_ended = -1;
    char checkpoint_path[256] = "sulci_state.ckpt", scenario_path[256] = "sulci_scenario.json",
         record_dir[256] = "sulci_frames";
    bool recording = false;
    std::int64_t record_index = 0, last_serial = 0, screenshot_index = 0;
    MessageLog log;
    std::size_t script_pos = 0;
    std::int64_t wait_until_step = -1, wait_frames = 0;
    int frames = 0;
    const auto start = std::chrono::steady_clock::now();
    auto fps_clock = start;
    int fps_frames = 0;
    double fps = 0;

    auto push_scenario = [&] { worker->commands().push(ApplyScenario{edit}); };
    auto push_stretch = [&](double lx, double ly) {
      worker->commands().push(SetStretch{lx, ly});
      asked_lx = lx;
      asked_serial = worker->snapshots().front().serial;
    };
    auto load_preset = [&](const Preset& p) {
      edit = p.scenario;
      worker->commands().push(ApplyScenario{edit});
      push_stretch(edit.load.lambda_x, edit.load.lambda_y);
      worker->commands().push(ResetSimulation{});
      isotropic = p.scenario.load.lambda_x == p.scenario.load.lambda_y;
      if (!isotropic)
        strain_ratio = float((p.scenario.load.lambda_y - 1.0) / (p.scenario.load.lambda_x - 1.0));
      // The paper's experiments run their protocol from the fresh layer.
      if (p.scenario.protocol.kind != ProtocolKind::kSteps) {
        worker->commands().push(StartProtocol{edit});
        wait_protocols_ended = worker->snapshots().front().protocols_ended + 1;
      }
      framed = false;
      log.add(p.name + ": " + p.watch);
    };
    if (!preset_error.empty()) log.add("error: " + preset_error);
    auto save_frame = [&](const std::string& path, int w, int h) {
      try {
        write_png(path, {w, h, renderer->read_pixels(w, h)});
        log.add("saved " + path);
      } catch (const std::exception& e) {
        log.add(std::string("error: ") + e.what());
      }
    };

    while (exit_code == 0 && !glfwWindowShouldClose(window)) {
      glfwPollEvents();
      const bool fresh = worker->snapshots().take();
      const GuiSnapshot& snap = worker->snapshots().front();
      if (fresh && snap.serial != last_serial) {
        renderer->set_surface(snap.surface);
        for (const auto& m : snap.messages) log.add(m);
        if (!framed) {
          camera = OrbitCamera::framing(preset, (settings.tile ? 2.0f : 1.0f) * snap.surface.box_x,
                                        (settings.tile ? 2.0f : 1.0f) * snap.surface.box_y,
                                        snap.surface.mean_height);
          framed = true;
        }
        if (first_step < 0) first_step = snap.diagnostics.step;
      }
      int fbw = 1, fbh = 1;
      glfwGetFramebufferSize(window, &fbw, &fbh);
      fbw = std::max(fbw, 1);
      fbh = std::max(fbh, 1);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();

      // Camera: drag to orbit, wheel to zoom, when the mouse is not on the panel.
      if (!io.WantCaptureMouse) {
        if (ImGui::IsMouseDown(0)) camera.orbit(-0.3f * io.MouseDelta.x, 0.3f * io.MouseDelta.y);
        if (io.MouseWheel != 0) camera.zoom(std::pow(0.9f, io.MouseWheel));
      }
      bool take_screenshot = false;
      const Diagnostics& d = snap.diagnostics;
      // The state owns the stretch: show it, or what was just asked for.
      if (asked_lx >= 0.0 && snap.serial > asked_serial + 1) asked_lx = -1.0;
      const double shown_lx = asked_lx >= 0.0 ? asked_lx : d.lambda_x;
      // Keyboard: space pause, S screenshot, R reset, arrows lambda.
      if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) worker->paused = !worker->paused;
        if (ImGui::IsKeyPressed(GLFW_KEY_S)) take_screenshot = true;
        if (ImGui::IsKeyPressed(GLFW_KEY_R)) worker->commands().push(ResetSimulation{});
        const int dir = ImGui::IsKeyPressed(GLFW_KEY_RIGHT)  ? 1
                        : ImGui::IsKeyPressed(GLFW_KEY_LEFT) ? -1
                                                             : 0;
        if (dir) {
          const double lx = std::clamp(shown_lx + 0.005 * dir, 0.3, 1.0);
          push_stretch(lx, isotropic ? lx : 1.0 + strain_ratio * (lx - 1.0));
        }
      }

      ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
      ImGui::SetNextWindowSize(ImVec2(370 * ui_scale, float(fbh) - 20), ImGuiCond_FirstUseEver);
      ImGui::Begin("Sulci");
      ImGui::Text("step %lld   %.0f steps/s   %.0f fps", static_cast<long long>(d.step),
                  snap.steps_per_second, fps);
      ImGui::Text("U/U_ref %.6f   kinetic %.3g", d.energy / d.energy_ref, d.kinetic);
      ImGui::Text("residual %.3g   contacts %lld   inverted %lld", d.residual,
                  static_cast<long long>(d.contacts), static_cast<long long>(d.inverted));
      ImGui::Text("dt %.4g   recoveries %lld", d.dt, static_cast<long long>(d.recoveries));
      ImGui::Text("sulci: %d I   %d Y   %d networks   %d junctions", d.sulci.I, d.sulci.Y,
                  d.sulci.networks, d.sulci.junctions);
      tip("Sulci found from self-contact: I = a line without junction, Y = a triple junction on a "
          "tree, network = "
          "junctions joined into cycles");

      if (ImGui::CollapsingHeader("Presets")) {
        for (const Preset& p : presets) {
          if (ImGui::Button(p.name.c_str())) load_preset(p);
          tip(p.watch.c_str());
        }
      }
      if (ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::Button(worker->paused ? "Run" : "Pause")) worker->paused = !worker->paused;
        tip("Pause or run the simulation (space)");
        ImGui::SameLine();
        if (ImGui::Button("Step")) {
          worker->paused = true;
          worker->single_steps += 1;
        }
        tip("Pause and advance one time step");
        ImGui::SameLine();
        if (ImGui::Button("Reset")) worker->commands().push(ResetSimulation{});
        tip("Start again from the perturbed homogeneous state (R)");
        int seed_i = int(seed);
        ImGui::SetNextItemWidth(120 * ui_scale);
        if (ImGui::InputInt("seed", &seed_i)) seed = std::max(0, seed_i);
        tip("Seed of the random surface perturbation");
        ImGui::SameLine();
        if (ImGui::Button("Re-perturb")) worker->commands().push(ResetSimulation{seed});
        tip("Restart from the homogeneous state with a new random perturbation of this seed");
      }
      if (ImGui::CollapsingHeader("Load and material", ImGuiTreeNodeFlags_DefaultOpen)) {
        bool changed = ImGui::Checkbox("isotropic", &isotropic);
        tip("lambda_x = lambda_y; otherwise lambda_y follows from the strain ratio eps_y/eps_x");
        float lx = float(shown_lx);
        changed |= ImGui::SliderFloat(isotropic ? "lambda" : "lambda_x", &lx, 0.3f, 1.0f, "%.3f");
        tip("Lateral stretch imposed by growth (arrows: -/+ 0.005). The Biot point is lambda = "
            "0.666");
        if (!isotropic) {
          changed |= ImGui::SliderFloat("eps_y/eps_x", &strain_ratio, 0.0f, 1.0f, "%.2f");
          tip("Strain ratio: 0 plane strain (stripes), 1 isotropic");
        }
        if (changed) push_stretch(lx, isotropic ? lx : 1.0 + double(strain_ratio) * (lx - 1.0));
        // One slider per live parameter; a change is sent to the simulation at once.
        auto parameter = [&](const char* label, double& value, float lo, float hi,
                             const char* format, ImGuiSliderFlags flags, const char* help) {
          float v = float(value);
          const bool moved = ImGui::SliderFloat(label, &v, lo, hi, format, flags);
          if (moved) value = v;
          tip(help);
          return moved;
        };
        bool material = parameter(
            "K / mu", edit.material.K, 1.0f, 100.0f, "%.1f", ImGuiSliderFlags_Logarithmic,
            "Bulk modulus over shear modulus: 30 nearly incompressible, 2 a compressible foam");
        bool dynamics = parameter(
            "damping gamma", edit.dynamics.gamma, 0.0f, 5.0f, "%.2f", 0,
            "Damping of nodal velocities, in units of node mass per unit time (paper: 1)");
        material |= parameter("viscosity eta", edit.material.eta, 0.0f, 2.0f, "%.2f", 0,
                              "Elemental viscosity of sigma_eta = eta D (paper: not given; 0)");
        dynamics |= parameter("dt factor", edit.dynamics.dt_factor, 0.05f, 2.0f, "%.2f", 0,
                              "Time step in units of the supplement's 0.1 a / sqrt(K)");
        if (material) worker->commands().push(SetMaterial{edit.material});
        if (dynamics) worker->commands().push(SetDynamics{edit.dynamics});
      }
      draw_protocol_panel(snap, edit, isotropic ? 1.0 : double(strain_ratio), *worker, ui_scale);
      if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
        const char* fields[] = {"compressive stress", "height", "energy density", "self-contact"};
        int field = int(settings.field);
        if (ImGui::Combo("colour", &field, fields, 4)) settings.field = SurfaceField(field);
        tip("Field that colours the surface (the paper's Fig. 1 uses the largest compressive "
            "stress)");
        ImGui::Checkbox("automatic range", &settings.auto_range);
        tip("Colour range from the 2nd to the 98th percentile of the field");
        if (!settings.auto_range) {
          ImGui::InputFloat("low", &settings.range_lo);
          tip("Value at the bottom of the colour bar");
          ImGui::InputFloat("high", &settings.range_hi);
          tip("Value at the top of the colour bar");
          if (!(settings.range_hi > settings.range_lo))
            settings.range_hi = settings.range_lo + 1.0f;
        }
        bool smooth = settings.samples > 1;
        if (ImGui::Checkbox("smooth edges", &smooth)) settings.samples = smooth ? 4 : 0;
        tip("4x multisampling: nicer edges, but software OpenGL drops below 30 frames per second");
        bool reframe = ImGui::Checkbox("tile 2 x 2", &settings.tile);
        tip("Draw the periodic cell four times so the pattern reads as continuous");
        if (ImGui::Button("Oblique view")) {
          preset = CameraPreset::kOblique;
          reframe = true;
        }
        tip("Look down at the layer from the side, as in the paper's Fig. 1");
        ImGui::SameLine();
        if (ImGui::Button("Top view")) {
          preset = CameraPreset::kTop;
          reframe = true;
        }
        tip("Look straight down");
        if (reframe) framed = false;
      }
      if (ImGui::CollapsingHeader("Mesh")) {
        int n[3] = {int(edit.mesh.nx), int(edit.mesh.ny), int(edit.mesh.nz)};
        ImGui::InputInt3("nx ny nz", n);
        tip("Nodes along x and y (even, periodic) and through the thickness; changing them "
            "restarts");
        edit.mesh.nx = n[0];
        edit.mesh.ny = n[1];
        edit.mesh.nz = n[2];
        if (ImGui::Button("Restart with this mesh")) confirm_restart = true;
        tip("Rebuild the layer with the mesh above (asks first)");
        if (confirm_restart) {
          ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "Discard the current state?");
          if (ImGui::Button("Yes, restart")) {
            push_scenario();
            confirm_restart = false;
            framed = false;
          }
          ImGui::SameLine();
          if (ImGui::Button("Cancel")) confirm_restart = false;
        }
      }
      if (ImGui::CollapsingHeader("Export")) {
        if (ImGui::Button("Screenshot (S)")) take_screenshot = true;
        tip("Save the window as sulci_screenshot_NNN.png in the working folder");
        ImGui::InputText("frames folder", record_dir, sizeof record_dir);
        tip("Folder for recorded frames (frames/frame_NNNNNN.png, as sulci run --frames)");
        if (ImGui::Checkbox("record frames", &recording) && recording) {
          std::error_code ec;
          std::filesystem::create_directories(std::string(record_dir) + "/frames", ec);
          if (ec) {
            log.add("error: cannot create " + std::string(record_dir) + "/frames: " + ec.message());
            recording = false;
          }
        }
        tip("Write one frame of the surface (without the panel) per simulation update");
        ImGui::InputText("checkpoint", checkpoint_path, sizeof checkpoint_path);
        tip("Path of the checkpoint to save or load");
        if (ImGui::Button("Save checkpoint"))
          worker->commands().push(SaveCheckpoint{checkpoint_path});
        tip("Write the whole state; sulci render and sulci resume read it");
        ImGui::SameLine();
        if (ImGui::Button("Load checkpoint")) {
          worker->commands().push(LoadCheckpoint{checkpoint_path});
          framed = false;
        }
        tip("Replace the current state with a saved one");
        ImGui::InputText("scenario file", scenario_path, sizeof scenario_path);
        tip("Path of the scenario JSON to write");
        if (ImGui::Button("Save scenario")) worker->commands().push(SaveScenario{scenario_path});
        tip("Write the current parameters as JSON, to repeat the run with sulci run");
      }
      if (ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) {
        std::vector<std::pair<float, float>> vs_time, vs_lambda;
        for (const auto& h : snap.history) {
          vs_time.push_back({float(h.time), float(h.energy_ratio)});
          vs_lambda.push_back({float(h.lambda), float(h.energy_ratio)});
        }
        xy_plot("U/U_ref against time", vs_time, 90 * ui_scale);
        xy_plot("U/U_ref against lambda", vs_lambda, 90 * ui_scale);
      }
      for (const auto& line : log.lines) {
        const bool bad = line.rfind("error", 0) == 0 || line.rfind("paused", 0) == 0 ||
                         line.find("rolled back") != std::string::npos;
        if (bad)
          ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", line.c_str());
        else
          ImGui::TextDisabled("%s", line.c_str());
      }
      ImGui::End();

      // The window's scenario is its own; it takes the worker's only when the
      // worker replaced it (a loaded checkpoint).
      if (snap.scenario_replaced != scenario_replaced) {
        edit = snap.scenario;
        scenario_replaced = snap.scenario_replaced;
      }

      if (!framed && snap.serial > 0) {
        camera = OrbitCamera::framing(preset, (settings.tile ? 2.0f : 1.0f) * snap.surface.box_x,
                                      (settings.tile ? 2.0f : 1.0f) * snap.surface.box_y,
                                      snap.surface.mean_height);
        framed = true;
      }
      renderer->draw(settings, camera, fbw, fbh);
      if (recording && fresh) {
        char name[64];
        std::snprintf(name, sizeof name, "/frames/frame_%06lld.png",
                      static_cast<long long>(record_index++));
        save_frame(record_dir + std::string(name), fbw, fbh);
      }
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (take_screenshot) {
        char name[64];
        std::snprintf(name, sizeof name, "sulci_screenshot_%03lld.png",
                      static_cast<long long>(screenshot_index++));
        save_frame(name, fbw, fbh);
      }
      if (fresh) last_serial = snap.serial;

      // The script: one command at a time, waits included.
      while (script_pos < script.size()) {
        const ScriptStep& s = script[script_pos];
        if (s.verb == "steps") {
          if (wait_until_step < 0) wait_until_step = d.step + std::stoll(s.args[0]);
          if (d.step < wait_until_step) break;
          wait_until_step = -1;
        } else if (s.verb == "frames") {
          if (wait_frames == 0) wait_frames = std::stoll(s.args[0]) + 1;
          if (--wait_frames > 0) break;
        } else if (s.verb == "lambda" || s.verb == "lambdas") {
          // The script may ask for what the slider allows.
          const double lx = std::stod(s.args[0]),
                       ly = std::stod(s.args[s.verb == "lambda" ? 0 : 1]);
          if (lx >= 0.3 && lx <= 1.0 && ly >= 0.3 && ly <= 1.0)
            push_stretch(lx, ly);
          else
            log.add("error: " + s.verb + " " + s.args[0] + " is out of range: allowed 0.3 to 1.0");
        } else if (s.verb == "preset") {
          const std::size_t k = std::size_t(std::max(0, std::stoi(s.args[0])));
          if (k < presets.size())
            load_preset(presets[k]);
          else
            log.add("error: no preset " + s.args[0]);
        } else if (s.verb == "field") {
          if (!parse_surface_field(s.args[0], &settings.field))
            log.add("error: unknown field " + s.args[0]);
        } else if (s.verb == "view") {
          if (!parse_camera_preset(s.args[0], &preset)) log.add("error: unknown view " + s.args[0]);
          framed = false;
        } else if (s.verb == "tile") {
          settings.tile = s.args[0] == "on";
          framed = false;
        } else if (s.verb == "ramp" || s.verb == "cycle") {
          // ramp TARGET [INCREMENT]; cycle TURN TARGET: start now, go on at once.
          if (s.verb == "ramp") {
            edit.protocol.target = std::stod(s.args[0]);
            if (s.args.size() > 1) edit.protocol.increment = std::stod(s.args[1]);
          } else {
            edit.protocol.turn = std::stod(s.args[0]);
            edit.protocol.target = std::stod(s.args[1]);
          }
          const ProtocolKind kind = s.verb == "ramp" ? ProtocolKind::kRamp : ProtocolKind::kCycle;
          worker->commands().push(
              StartProtocol{protocol_scenario(edit, kind, isotropic ? 1.0 : double(strain_ratio))});
          wait_protocols_ended = snap.protocols_ended + 1;
        } else if (s.verb == "relax") {
          if (!s.args.empty()) edit.protocol.tolerance = std::stod(s.args[0]);
          worker->commands().push(
              StartProtocol{newton_relax_scenario(edit, isotropic ? 1.0 : double(strain_ratio))});
          wait_protocols_ended = snap.protocols_ended + 1;
        } else if (s.verb == "mold") {
          if (s.args.size() > 1) edit.mold.spacing = std::stod(s.args[1]);
          const auto pattern = parse_mode<MoldPattern>(s.args[0]);
          if (pattern && *pattern != MoldPattern::kNone) {
            edit.mold.pattern = *pattern;
            worker->commands().push(PressMold{edit.mold});
          } else {
            log.add("error: mold " + s.args[0] + " is unknown: allowed square or hex");
          }
        } else if (s.verb == "release") {
          worker->commands().push(ReleaseMold{});
        } else if (s.verb == "wait") {
          // Until the protocol the script started last has ended.
          if (snap.protocols_ended < wait_protocols_ended) break;
        } else if (s.verb == "pause") {
          worker->paused = true;
        } else if (s.verb == "run") {
          worker->paused = false;
        } else if (s.verb == "screenshot") {
          save_frame(s.args[0], fbw, fbh);
        } else if (s.verb == "save") {
          worker->commands().push(SaveCheckpoint{s.args[0]});
        } else if (s.verb == "scenario") {
          worker->commands().push(SaveScenario{s.args[0]});
        } else if (s.verb == "quit") {
          glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
        ++script_pos;
      }

      glfwSwapBuffers(window);
      ++frames;
      ++fps_frames;
      const auto now = std::chrono::steady_clock::now();
      const double since = std::chrono::duration<double>(now - fps_clock).count();
      if (since > 0.5) {
        fps = fps_frames / since;
        fps_frames = 0;
        fps_clock = now;
      }
      // Time to the first sulcus, from launch: what a lecture's audience waits.
      if (o.benchmark_sulci_seconds > 0) {
        const double seconds = std::chrono::duration<double>(now - launch).count();
        const int counted = d.sulci.I + d.sulci.Y + d.sulci.networks;
        if (counted > 0 || seconds > o.benchmark_sulci_seconds) {
          if (counted > 0)
            std::printf(
                "sulci benchmark: first sulcus counted %.2f s after launch, at step %lld (%d I, "
                "%d Y, %d networks; %d x %d x %d nodes, lambda %.3f)\n",
                seconds, static_cast<long long>(d.step), d.sulci.I, d.sulci.Y, d.sulci.networks,
                snap.surface.nx, snap.surface.ny, int(snap.scenario.mesh.nz), d.lambda_x);
          else
            std::printf("sulci benchmark: no sulcus within %.1f s of launch (step %lld)\n", seconds,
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
            frames, seconds, frames / seconds, fbw, fbh,
            double(d.step - std::max<std::int64_t>(first_step, 0)) / seconds,
            static_cast<long long>(d.step - std::max<std::int64_t>(first_step, 0)), snap.surface.nx,
            snap.surface.ny, int(snap.scenario.mesh.nz));
        glfwSetWindowShouldClose(window, GLFW_TRUE);
      }
    }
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
