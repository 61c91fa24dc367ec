#include "app/gui/protocol_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/widgets.h"

namespace sulci {

Scenario ProtocolPanel::protocol_scenario(const Scenario& edit, const std::string& kind, double ratio) const {
  Scenario s = edit;
  s.protocol.kind = kind;
  s.protocol.target = target;
  s.protocol.increment = increment;
  s.protocol.tolerance = tolerance;
  s.protocol.max_steps = max_steps;
  s.protocol.turn = turn;
  s.protocol.hold_steps = kind == "cycle" ? hold_steps : 0;  // a ramp goes on from the state at hand
  s.protocol.mold_steps = mold_steps;
  s.protocol.strain_ratio = ratio;
  s.mold = mold_spec(pattern ? "hex" : "square");
  return s;
}

void ProtocolPanel::take_settings(const Scenario& s) {
  const ProtocolSpec& p = s.protocol;
  target = float(p.target);
  increment = float(p.increment);
  tolerance = float(p.tolerance);
  max_steps = int(std::min<std::int64_t>(p.max_steps, 1000000));
  turn = float(p.turn);
  if (p.hold_steps > 0) hold_steps = int(std::min<std::int64_t>(p.hold_steps, 1000000));
  mold_steps = int(std::min<std::int64_t>(p.mold_steps, 1000000));
  if (s.mold.pattern != "none") pattern = s.mold.pattern == "hex" ? 1 : 0;
  spacing = float(s.mold.spacing);
  depth = float(s.mold.depth);
}

MoldSpec ProtocolPanel::mold_spec(const std::string& name) const {
  MoldSpec m;
  m.pattern = name;
  m.spacing = spacing;
  m.depth = depth;
  return m;
}

void ProtocolPanel::draw(const GuiSnapshot& snap, Scenario& edit, double ratio, SimulationWorker& worker,
                         float ui_scale) {
  if (ImGui::CollapsingHeader("Protocols", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderFloat("target lambda", &target, 0.3f, 1.0f, "%.3f");
    tip("A ramp or cycle ends here; unloading past about 0.73 unfolds the sulci (paper: 0.729)");
    ImGui::SliderFloat("increment", &increment, 0.001f, 0.05f, "%.3f", ImGuiSliderFlags_Logarithmic);
    tip("Change of lambda_x per relaxation stage: the rate of a ramp");
    ImGui::SliderFloat("tolerance", &tolerance, 1e-4f, 1.0f, "%.4f", ImGuiSliderFlags_Logarithmic);
    tip("A stage is relaxed when the largest nodal force is below this");
    ImGui::SliderInt("max steps", &max_steps, 50, 20000, "%d", ImGuiSliderFlags_Logarithmic);
    tip("Cap on the steps of one stage");
    ImGui::SliderFloat("cycle turn", &turn, 0.3f, 1.0f, "%.3f");
    tip("A cycle loads from the current lambda down to here, holds until sulci form, then unloads to the target");
    const bool running = snap.protocol_running;
    if (running) {
      ImGui::Text("%s: stage %lld of %lld", snap.protocol_kind.c_str(), static_cast<long long>(snap.protocol_stage + 1),
                  static_cast<long long>(snap.protocol_stages));
      if (ImGui::Button("Stop")) worker.commands().push(StopProtocol{});
      tip("Stop the protocol; the layer stays where it is");
    } else {
      if (ImGui::Button("Ramp")) worker.commands().push(StartProtocol{protocol_scenario(edit, "ramp", ratio)});
      tip("Load or unload quasistatically from the current lambda to the target, keeping eps_y/eps_x: watch Y's "
          "turn into I's near 0.61 and unfold near 0.73");
      ImGui::SameLine();
      if (ImGui::Button("Cycle")) worker.commands().push(StartProtocol{protocol_scenario(edit, "cycle", ratio)});
      tip("The supplement's loading/unloading cycle: flat until the Biot point on loading, sulci kept on unloading");
      ImGui::SameLine();
      if (ImGui::Button("Relax")) worker.commands().push(StartProtocol{protocol_scenario(edit, "relax", ratio)});
      tip("Relax at the current lambda until the residual is below the tolerance");
    }
    const char* integrators[] = {"damped (paper)", "FIRE"};
    int integrator = edit.dynamics.integrator == "fire" ? 1 : 0;
    if (ImGui::Combo("minimiser", &integrator, integrators, 2)) {
      edit.dynamics.integrator = integrator ? "fire" : "damped";
      worker.commands().push(ApplyScenario{edit});
    }
    tip("The supplement's damped dynamics, or FIRE 2.0, which relaxes each stage in far fewer steps");
    if (!snap.protocol_points.empty()) {
      std::vector<std::pair<float, float>> pts;
      for (const ProtocolPoint& p : snap.protocol_points)
        pts.push_back({float(p.lambda_x), float(p.energy / p.energy_ref)});
      xy_plot("protocol: U/U_ref at the end of each stage against lambda_x", pts, 80 * ui_scale);
    }
  }
  if (ImGui::CollapsingHeader("Mold", ImGuiTreeNodeFlags_DefaultOpen)) {
    const char* patterns[] = {"square lattice of I's", "hexagonal lattice of Y's"};
    ImGui::Combo("pattern", &pattern, patterns, 2);
    tip("Square: two horizontal and two vertical I's per cell (stable for lambda >~ 0.61). Hexagonal: Y's with "
        "arms at 120 degrees (stable for lambda <~ 0.63)");
    ImGui::SliderFloat("spacing / h", &spacing, 0.0f, 6.0f, spacing > 0 ? "%.2f" : "box");
    tip("Unit-cell side in units of the thickness h; whole cells are fitted to the box (0: the box is one cell). "
        "Paper optimum: a_s ~ 3 h, a_h ~ 2 h");
    ImGui::SliderFloat("depth / h", &depth, 0.05f, 0.8f, "%.2f");
    tip("How deep the stamp's ridges press; shallow imprints may reorganise after release");
    const std::string name = pattern ? "hex" : "square";
    if (!snap.mold_pressed) {
      if (ImGui::Button("Press mold")) worker.commands().push(PressMold{mold_spec(name)});
      tip("Lower the stamp onto the layer (over 600 steps); it stays until released");
    } else if (ImGui::Button("Release mold")) {
      worker.commands().push(ReleaseMold{});
    }
    if (snap.mold_pressed) tip("Lift the stamp: the imprinted sulci stay (the transition is hysteretic)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90 * ui_scale);
    ImGui::InputInt("press steps", &mold_steps, 100, 500);
    if (mold_steps < 1) mold_steps = 1;
    tip("Steps the mold stays pressed in 'Mold and release'");
    if (!snap.protocol_running && ImGui::Button("Mold and release"))
      worker.commands().push(StartProtocol{protocol_scenario(edit, "mold", ratio)});
    tip("Press the mold for the press steps, release it, then relax: the paper's Fig. 2 patterns");
  }
}

}  // namespace sulci
