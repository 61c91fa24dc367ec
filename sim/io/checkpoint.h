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
/// the last good state (the rollback target) in the same layout; then
/// (version 4, which also adds a force-pass flag after the mold depth of
/// each state) a u64 count and, for each file written beside the
/// checkpoint, a u64 name length, the name, a u64 count of its rows (or
/// frames) and a u64 digest of them. Every number is checked on reading:
/// finite, in range, and the mesh's size.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/dynamics/simulation.h"
#include "sim/scenario/scenario.h"

namespace sulci {

inline constexpr unsigned kCheckpointVersion = 4;

/// The fingerprint of one file (or set of files) a run wrote beside its
/// checkpoint, as it stood at the checkpoint's step: how many rows or
/// frames it held and their digest. Resume compares the folder with it.
struct RecordDigest {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t digest = 0;
  bool operator==(const RecordDigest&) const = default;
};

/// A checkpoint that cannot be read: the message says why (missing,
/// truncated, corrupt, other version).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a checkpoint holds.
/// The start of every checkpoint file, for check_replaceable.
inline constexpr const char* kCheckpointSignature = "SULCICKP";

struct Checkpoint {
  Scenario scenario;
  DynamicState state;
  DynamicState last_good;    ///< the rollback target; empty x when not stored (versions 1, 2)
  bool has_records = false;  ///< version 4 and later keep the records below
  std::vector<RecordDigest> records;
};

/// At most this many records, each name at most kMaxRecordName bytes.
inline constexpr std::size_t kMaxRecords = 16, kMaxRecordName = 64;

/// Serialise to the file format's bytes.
std::string encode_checkpoint(const Scenario& scenario, const DynamicState& state,
                              const DynamicState& last_good = {},
                              const std::vector<RecordDigest>& records = {});

/// Parse bytes; `origin` names the source in errors. Throws CheckpointError.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& origin);

/// Write a simulation's checkpoint atomically (throws OutputError).
void save_checkpoint(const std::string& path, const Simulation& sim,
                     const std::vector<RecordDigest>& records = {});

/// Read a checkpoint file (throws CheckpointError).
Checkpoint load_checkpoint(const std::string& path);

}  // namespace sulci
