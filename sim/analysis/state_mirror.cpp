#include "sim/analysis/state_mirror.h"

#include "sim/analysis/sulcus_analysis.h"
#include "sim/analysis/surface_snapshot_builder.h"

namespace sulci {

StateCopy copy_state(const Simulation& sim) {
  StateCopy c{sim.scenario(), sim.state(), 0.0};
  if (sim.mold()) c.mold_top = sim.mold()->top();
  return c;
}

StateFigures StateMirror::measure(const StateCopy& copy) {
  // A new mesh needs a new simulation; new parameters only re-derive.
  std::string parameters = to_json(copy.scenario);
  // Copies of one run follow each other: the contact lists are kept.
  bool fresh = false;
  if (!sim_ || !(sim_->scenario().mesh == copy.scenario.mesh)) {
    sim_ = std::make_unique<Simulation>(copy.scenario);
    fresh = true;
  } else if (parameters != parameters_) {
    sim_->update_parameters(copy.scenario);
    fresh = true;
  }
  parameters_ = std::move(parameters);
  if (fresh)
    sim_->restore(copy.state);
  else
    sim_->follow(copy.state);
  // restore() presses a mold at the current stretch; the original's may
  // have been pressed at another one, so its underside is taken as it is.
  if (copy.state.mold_pressed && sim_->mold() && sim_->mold()->top() != copy.mold_top)
    sim_->press_mold_at(copy.mold_top);
  StateFigures f;
  f.diagnostics = measure_state(*sim_);
  f.surface = make_surface_snapshot(*sim_, f.diagnostics);
  return f;
}

}  // namespace sulci
