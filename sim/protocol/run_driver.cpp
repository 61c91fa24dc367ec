#include "sim/protocol/run_driver.h"

#include <algorithm>
#include <utility>

namespace sulci {

RunDriver::RunDriver(Simulation& sim, std::unique_ptr<ProtocolRunner> protocol)
    : sim_(&sim), protocol_(std::move(protocol)), faults_seen_(sim.faults().size()) {}

void RunDriver::rebase(Simulation& sim) {
  sim_ = &sim;
  faults_seen_ = sim.faults().size();
  set_protocol(nullptr);
}

void RunDriver::set_protocol(std::unique_ptr<ProtocolRunner> protocol) {
  protocol_ = std::move(protocol);
  finished_reported_ = false;
}

StepEvents RunDriver::step() {
  StepEvents e;
  // A state restored in place has forgotten its faults: count from there.
  faults_seen_ = std::min(faults_seen_, sim_->faults().size());
  try {
    e.residual = sim_->advance(1);
    e.stepped = true;
  } catch (const SimulationFault& fault) {
    e.stopped = true;
    e.stop_message = fault.what();
  }
  const std::vector<FaultEvent>& all = sim_->faults();
  e.faults.assign(all.begin() + std::ptrdiff_t(faults_seen_), all.end());
  faults_seen_ = all.size();
  // A rollback (or the last one, when the run gave up) returns to a state
  // the protocol has already seen: it takes no step.
  e.rolled_back = !e.faults.empty() || e.stopped;
  if (protocol_ && !e.rolled_back && protocol_->after_step(*sim_, e.residual))
    e.stage_ended = protocol_->points().back();
  // A run that cannot go on has not finished its protocol, whatever its stage says.
  if (protocol_ && !e.stopped && !finished_reported_ && protocol_->done(*sim_)) {
    e.finished = true;
    finished_reported_ = true;
  }
  return e;
}

}  // namespace sulci
