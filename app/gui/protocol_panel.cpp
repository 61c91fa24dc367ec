#include "app/gui/protocol_panel.h"

#include <imgui.h>

#include <cstdint>

#include "app/gui/widgets.h"

namespace sulci {

void set_window_protocol_defaults(Scenario& s) {
  s.protocol.target = 0.67;
  s.protocol.increment = 0.005;
  s.protocol.tolerance = 0.02;
  s.protocol.max_steps = 2000;
  s.protocol.turn = 0.54;
  s.protocol.hold_steps = 4000;
  s.protocol.mold_steps = 1500;
  if (s.mold.pattern == MoldPattern::kNone) s.mold.pattern = MoldPattern::kHex;
}

Scenario protocol_scenario(const Scenario& edit, ProtocolKind kind, double ratio) {
  Scenario s = edit;
  s.protocol.kind = kind;
  // A ramp goes on from the state at hand; only a cycle's turn holds.
  if (kind != ProtocolKind::kCycle) s.protocol.hold_steps = 0;
  s.protocol.strain_ratio = ratio;
  if (s.mold.pattern == MoldPattern::kNone) s.mold.pattern = MoldPattern::kHex;
  return s;
}

Scenario newton_relax_scenario(const Scenario& edit, double ratio) {
  Scenario s = protocol_scenario(edit, ProtocolKind::kRelax, ratio);
  s.dynamics.integrator = Integrator::kNewton;
  return s;
}

namespace {

// Sliders straight on the scenario's doubles and integers.
bool slider(const char* label, double& v, double lo, double hi, const char* format,
            ImGuiSliderFlags flags = 0) {
  // Typed-in values (ctrl-click) stay within what the slider shows.
  return ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &lo, &hi, format,
                             flags | ImGuiSliderFlags_AlwaysClamp);
}
bool slider(const char* label, std::int64_t& v, std::int64_t lo, std::int64_t hi,
            ImGuiSliderFlags flags = 0) {
  return ImGui::SliderScalar(label, ImGuiDataType_S64, &v, &lo, &hi, "%lld",
                             flags | ImGuiSliderFlags_AlwaysClamp);
}

}  // namespace

void draw_protocol_panel(const GuiSnapshot& snap, Scenario& edit, double ratio,
                         SimulationWorker& worker, float ui_scale, bool open_mold) {
  ProtocolSpec& p = edit.protocol;
  MoldSpec& mold = edit.mold;
  if (ImGui::CollapsingHeader("Protocols", ImGuiTreeNodeFlags_DefaultOpen)) {
    slider("target lambda", p.target, 0.3, 1.0, "%.3f");
    tip("A ramp or cycle ends here; unloading past about 0.73 unfolds the sulci (paper: 0.729)");
    slider("increment", p.increment, 0.001, 0.05, "%.3f", ImGuiSliderFlags_Logarithmic);
    tip("Change of lambda_x per relaxation stage: the rate of a ramp");
    slider("tolerance", p.tolerance, 1e-4, 1.0, "%.4f", ImGuiSliderFlags_Logarithmic);
    tip("A stage is relaxed when the largest nodal force is below this");
    slider("max steps", p.max_steps, 50, 20000, ImGuiSliderFlags_Logarithmic);
    tip("Cap on the steps of one stage");
    slider("cycle turn", p.turn, 0.3, 1.0, "%.3f");
    tip("A cycle loads from the current lambda down to here, holds until sulci form, then unloads "
        "to the target");
    const bool running = snap.protocol_running;
    if (running) {
      ImGui::Text("%s: stage %lld of %lld", mode_name(snap.protocol_kind).c_str(),
                  static_cast<long long>(snap.protocol_stage + 1),
                  static_cast<long long>(snap.protocol_stages));
      if (snap.newton_running)
        ImGui::TextWrapped(
            "Newton iteration %lld: residual %.3g (tolerance %.3g), %d CG iterations",
            static_cast<long long>(snap.newton_iterations), snap.newton.residual,
            snap.scenario.protocol.tolerance, snap.newton.cg_iterations);
      if (ImGui::Button("Stop")) worker.commands().push(StopProtocol{});
      tip("Stop the protocol; the layer stays where it is");
    } else {
      if (ImGui::Button("Ramp"))
        worker.commands().push(StartProtocol{protocol_scenario(edit, ProtocolKind::kRamp, ratio)});
      tip("Load or unload quasistatically from the current lambda to the target, keeping "
          "eps_y/eps_x: watch Y's "
          "turn into I's near 0.61 and unfold near 0.73");
      ImGui::SameLine();
      if (ImGui::Button("Cycle"))
        worker.commands().push(StartProtocol{protocol_scenario(edit, ProtocolKind::kCycle, ratio)});
      tip("The supplement's loading/unloading cycle: flat until the Biot point on loading, sulci "
          "kept on unloading");
      ImGui::SameLine();
      if (ImGui::Button("Relax"))
        worker.commands().push(StartProtocol{newton_relax_scenario(edit, ratio)});
      tip("Relax at the current lambda by Newton's method until the largest nodal force is below "
          "the tolerance; stepping goes on with the dynamics afterwards");
    }
    const char* integrators[] = {"damped (paper)", "FIRE"};
    int integrator = edit.dynamics.integrator == Integrator::kFire ? 1 : 0;
    if (ImGui::Combo("minimiser", &integrator, integrators, 2)) {
      edit.dynamics.integrator = integrator ? Integrator::kFire : Integrator::kDamped;
      worker.commands().push(ApplyScenario{edit});
    }
    tip("The supplement's damped dynamics, or FIRE 2.0, which relaxes each stage in far fewer "
        "steps");
    if (!snap.protocol_points.empty()) {
      std::vector<std::pair<float, float>> pts;
      for (const ProtocolPoint& point : snap.protocol_points)
        pts.push_back(
            {float(point.state.lambda_x), float(point.state.energy / point.state.energy_ref)});
      xy_plot("Energy at the end of each stage", {"lambda_x (stretch)", "U/U_ref"}, pts,
              80 * ui_scale);
    }
  }
  if (open_mold) ImGui::SetNextItemOpen(true);
  if (ImGui::CollapsingHeader("Mold")) {
    const char* patterns[] = {"square lattice of I's", "hexagonal lattice of Y's"};
    int pattern = mold.pattern == MoldPattern::kSquare ? 0 : 1;
    if (ImGui::Combo("pattern", &pattern, patterns, 2))
      mold.pattern = pattern ? MoldPattern::kHex : MoldPattern::kSquare;
    tip("Square: two horizontal and two vertical I's per cell (stable for lambda >~ 0.61). "
        "Hexagonal: Y's with "
        "arms at 120 degrees (stable for lambda <~ 0.63)");
    slider("spacing / h", mold.spacing, 0.0, 6.0, mold.spacing > 0 ? "%.2f" : "box");
    tip("Unit-cell side in units of the thickness h; whole cells are fitted to the box (0: the box "
        "is one cell). "
        "Paper optimum: a_s ~ 3 h, a_h ~ 2 h");
    slider("depth / h", mold.depth, 0.05, 0.8, "%.2f");
    tip("How deep the stamp's ridges press; shallow imprints may reorganise after release");
    if (!snap.mold_pressed) {
      if (ImGui::Button("Press mold")) worker.commands().push(PressMold{mold});
      tip("Lower the stamp onto the layer (over 600 steps); it stays until released");
    } else if (ImGui::Button("Release mold")) {
      worker.commands().push(ReleaseMold{});
    }
    if (snap.mold_pressed)
      tip("Lift the stamp: the imprinted sulci stay (the transition is hysteretic)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90 * ui_scale);
    const std::int64_t step = 100, fast_step = 500;
    ImGui::InputScalar("press steps", ImGuiDataType_S64, &p.mold_steps, &step, &fast_step);
    if (p.mold_steps < 1) p.mold_steps = 1;
    tip("Steps the mold stays pressed in 'Mold and release'");
    if (!snap.protocol_running && ImGui::Button("Mold and release"))
      worker.commands().push(StartProtocol{protocol_scenario(edit, ProtocolKind::kMold, ratio)});
    tip("Press the mold for the press steps, release it, then relax: the paper's Fig. 2 patterns");
  }
}

}  // namespace sulci
