#pragma once
/// @file checkpoint.h
/// Versioned binary checkpoints: the scenario (as JSON) and the evolving
/// state, guarded by a checksum, written atomically.
///
/// Layout (little-endian): "SULCICKP", u32 version, u32 0, u64 payload size,
/// payload, u64 FNV-1a checksum of the payload. The payload holds the
/// scenario JSON, step, time, lambda_x, lambda_y, dt_scale, recoveries, the
/// FIRE state, the protocol's stage, steps in it and mold flag (version 2), then positions and
/// velocities as float64; then (version 3) a u64 flag and, when it is 1,
/// the last good state (the rollback target) in the same layout. Every
/// number is checked on reading: finite, in range, and the mesh's size.

#include <stdexcept>
#include <string>

#include "sim/dynamics/simulation.h"
#include "sim/scenario/scenario.h"

namespace sulci {

inline constexpr unsigned kCheckpointVersion = 3;

/// A checkpoint that cannot be read: the message says why (missing,
/// truncated, corrupt, other version).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a checkpoint holds.
struct Checkpoint {
  Scenario scenario;
  DynamicState state;
  DynamicState last_good;  ///< the rollback target; empty x when not stored (versions 1, 2)
};

/// Serialise to the file format's bytes.
std::string encode_checkpoint(const Scenario& scenario, const DynamicState& state,
                              const DynamicState& last_good = {});

/// Parse bytes; `origin` names the source in errors. Throws CheckpointError.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& origin);

/// Write a simulation's checkpoint atomically (throws OutputError).
void save_checkpoint(const std::string& path, const Simulation& sim);

/// Read a checkpoint file (throws CheckpointError).
Checkpoint load_checkpoint(const std::string& path);

}  // namespace sulci
