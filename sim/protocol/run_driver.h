#pragma once
/// @file run_driver.h
/// One step of a run and what it did: the loop of `sulci run`/`resume` and
/// the window's simulation thread share it, so the handling of faults,
/// rollbacks, stage ends and the protocol's end exists once.
///
/// A step is sim.advance(1). Faults it recovered from (each a rollback) are
/// reported once; a SimulationFault stops the run (the last good state
/// stays in place). The protocol, if any, sees the step only when nothing
/// rolled back, as protocol.csv and checkpoints expect.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/dynamics/simulation.h"
#include "sim/protocol/protocol_runner.h"

namespace sulci {

/// What one RunDriver::step() did.
struct StepEvents {
  /// advance() returned: a step was taken (or undone by a rollback).
  bool stepped = false;
  double residual = 0.0;  ///< advance()'s residual (0 when stopped)
  /// Faults recovered from during the step, oldest first; each rolled the
  /// state back to an earlier step.
  std::vector<FaultEvent> faults;
  /// The state went back to a step already taken (faults, or stopped): rows
  /// written after it are stale and the protocol did not see the step.
  bool rolled_back = false;
  /// advance() threw SimulationFault: the run cannot go on.
  bool stopped = false;
  std::string stop_message;  ///< its what()
  /// The stage that ended with this step (the next one has begun).
  std::optional<ProtocolPoint> stage_ended;
  /// The protocol's last stage has ended; reported once per protocol.
  bool finished = false;
};

/// Steps one Simulation, with or without a protocol. The simulation is not
/// owned (the caller may replace it and rebase()); the protocol is.
class RunDriver {
 public:
  /// Faults already in sim.faults() count as reported.
  explicit RunDriver(Simulation& sim, std::unique_ptr<ProtocolRunner> protocol = nullptr);

  /// Drive another simulation (a reset, a loaded checkpoint, a new mesh):
  /// its faults so far count as reported, and the protocol, which belonged
  /// to the old one, is dropped.
  void rebase(Simulation& sim);

  /// Run this protocol from the next step on (null: none); replaces any other.
  void set_protocol(std::unique_ptr<ProtocolRunner> protocol);
  /// The protocol being run, or null.
  ProtocolRunner* protocol() const { return protocol_.get(); }
  /// Whether a protocol is set and its last stage has ended.
  bool protocol_done() const { return protocol_ && protocol_->done(*sim_); }

  Simulation& simulation() const { return *sim_; }

  /// Take one step and say what it did.
  StepEvents step();

 private:
  Simulation* sim_;
  std::unique_ptr<ProtocolRunner> protocol_;
  std::size_t faults_seen_ = 0;
  bool finished_reported_ = false;
};

}  // namespace sulci
