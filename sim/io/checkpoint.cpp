#include "sim/io/checkpoint.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/atomic_file.h"
#include "common/digest.h"

namespace sulci {

namespace {

constexpr char kMagic[8] = {'S', 'U', 'L', 'C', 'I', 'C', 'K', 'P'};

std::uint64_t fnv1a(const char* data, std::size_t n) {
  return digest_bytes(std::string_view(data, n));
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// Reads fixed-size values from a byte range, refusing to run past its end.
class Reader {
 public:
  Reader(const std::string& bytes, std::size_t pos, std::size_t end, const std::string& origin)
      : bytes_(bytes), pos_(pos), end_(end), origin_(origin) {}
  template <class T>
  T get() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void need(std::size_t n) const {
    if (n > end_ - pos_)
      throw CheckpointError(origin_ +
                            ": checkpoint payload is malformed (fields run past its end)");
  }
  std::string text(std::size_t n) {
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == end_; }
  void doubles(double* dst, std::size_t n) {
    need(n * sizeof(double));
    std::memcpy(dst, bytes_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
  }

 private:
  const std::string& bytes_;
  std::size_t pos_, end_;
  const std::string& origin_;
};

}  // namespace

namespace {

void put_state(std::string& payload, const DynamicState& state) {
  put(payload, std::int64_t(state.step));
  put(payload, state.time);
  put(payload, state.lambda_x);
  put(payload, state.lambda_y);
  put(payload, state.dt_scale);
  put(payload, std::int64_t(state.recoveries));
  put(payload, state.fire_dt_ratio);
  put(payload, state.fire_alpha);
  put(payload, std::int64_t(state.fire_positive_steps));
  put(payload, std::int64_t(state.protocol_stage));
  put(payload, std::int64_t(state.protocol_stage_steps));
  put(payload, std::int64_t(state.mold_pressed ? 1 : 0));
  put(payload, state.mold_depth);
  put(payload, std::int64_t(state.precise_forces ? 1 : 0));
  put(payload, std::uint64_t(state.x.size()));
  payload.append(reinterpret_cast<const char*>(state.x.data()), state.x.size() * sizeof(double));
  payload.append(reinterpret_cast<const char*>(state.v.data()), state.v.size() * sizeof(double));
}

bool finite_all(const std::vector<double>& v) {
  for (const double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

// One state as written by put_state (version 1 lacks the protocol fields),
// each number checked against what a run can produce.
DynamicState get_state(Reader& r, unsigned version, const Scenario& scenario,
                       const std::string& origin) {
  DynamicState st;
  st.step = r.get<std::int64_t>();
  st.time = r.get<double>();
  st.lambda_x = r.get<double>();
  st.lambda_y = r.get<double>();
  st.dt_scale = r.get<double>();
  st.recoveries = r.get<std::int64_t>();
  st.fire_dt_ratio = r.get<double>();
  st.fire_alpha = r.get<double>();
  st.fire_positive_steps = r.get<std::int64_t>();
  // Version 2 added where a protocol stands; version 1 runs were plain steps.
  if (version >= 2) {
    st.protocol_stage = r.get<std::int64_t>();
    st.protocol_stage_steps = r.get<std::int64_t>();
    const auto pressed = r.get<std::int64_t>();
    if (st.protocol_stage < 0 || st.protocol_stage_steps < 0 || (pressed != 0 && pressed != 1))
      throw CheckpointError(origin + " holds an invalid protocol position");
    st.mold_pressed = pressed == 1;
    st.mold_depth = r.get<double>();
    if (!(st.mold_depth >= 0.0 && st.mold_depth <= 1.0))
      throw CheckpointError(origin + " holds an invalid mold depth");
  }
  // Version 4 added whether a stage asked for the reference pass.
  if (version >= 4) {
    const auto precise = r.get<std::int64_t>();
    if (precise != 0 && precise != 1)
      throw CheckpointError(origin + " holds an invalid force-pass flag");
    st.precise_forces = precise == 1;
  }
  if (!(st.dt_scale > 0.0 && st.dt_scale <= 1.0))
    throw CheckpointError(origin + " holds an invalid time-step scale " +
                          std::to_string(st.dt_scale));
  if (st.step < 0 || !(st.time >= 0.0 && std::isfinite(st.time)) || st.recoveries < 0)
    throw CheckpointError(origin + " holds an invalid step, time or recovery count (step " +
                          std::to_string(st.step) + ", time " + std::to_string(st.time) + ")");
  for (const double l : {st.lambda_x, st.lambda_y})
    if (!(l > 0.0 && l <= 4.0))
      throw CheckpointError(origin + " holds an invalid stretch " + std::to_string(l) +
                            "; allowed (0, 4]");
  if (!(std::isfinite(st.fire_dt_ratio) && st.fire_dt_ratio > 0.0 && std::isfinite(st.fire_alpha) &&
        st.fire_alpha >= 0.0 && st.fire_alpha <= 1.0) ||
      st.fire_positive_steps < 0)
    throw CheckpointError(origin + " holds an invalid FIRE state");
  const auto n = r.get<std::uint64_t>();
  const std::uint64_t expected =
      3ull * std::uint64_t(scenario.mesh.nx * scenario.mesh.ny * scenario.mesh.nz);
  if (n != expected)
    throw CheckpointError(origin + " holds " + std::to_string(n) +
                          " coordinates but its mesh needs " + std::to_string(expected));
  r.need(2 * n * sizeof(double));
  st.x.resize(n);
  st.v.resize(n);
  r.doubles(st.x.data(), n);
  r.doubles(st.v.data(), n);
  if (!finite_all(st.x) || !finite_all(st.v))
    throw CheckpointError(origin + " holds positions or velocities that are not finite numbers");
  return st;
}

}  // namespace

std::string encode_checkpoint(const Scenario& scenario, const DynamicState& state,
                              const DynamicState& last_good,
                              const std::vector<RecordDigest>& records) {
  if (records.size() > kMaxRecords)
    throw CheckpointError("a checkpoint keeps at most " + std::to_string(kMaxRecords) + " records");
  // One buffer, sized first: a checkpoint of a large lattice costs its own
  // size once, not the copies of a growing string.
  const std::string json = to_json(scenario);
  constexpr std::size_t header = sizeof kMagic + 4 + 4 + 8, fixed = 15 * 8;
  const std::size_t arrays =
      (state.x.size() + state.v.size() + last_good.x.size() + last_good.v.size()) * sizeof(double);
  std::string out;
  out.reserve(header + 8 + json.size() + 2 * fixed + 8 + arrays + 8 +
              records.size() * (24 + kMaxRecordName) + 8);
  out.append(kMagic, sizeof kMagic);
  put(out, std::uint32_t(kCheckpointVersion));
  put(out, std::uint32_t(0));
  put(out, std::uint64_t(0));  // the payload's size, set below
  put(out, std::uint64_t(json.size()));
  out += json;
  put_state(out, state);
  // Version 3: the rollback target, so a resumed run rolls back where the
  // uninterrupted one would.
  put(out, std::uint64_t(last_good.x.empty() ? 0 : 1));
  if (!last_good.x.empty()) put_state(out, last_good);
  // Version 4: what the files beside it held, so resume can tell an edited
  // or spliced folder from the run's own.
  put(out, std::uint64_t(records.size()));
  for (const RecordDigest& record : records) {
    if (record.name.empty() || record.name.size() > kMaxRecordName)
      throw CheckpointError("a record name must have 1 to " + std::to_string(kMaxRecordName) +
                            " bytes");
    put(out, std::uint64_t(record.name.size()));
    out += record.name;
    put(out, record.count);
    put(out, record.digest);
  }
  const std::uint64_t size = out.size() - header;
  std::memcpy(out.data() + header - 8, &size, 8);
  put(out, fnv1a(out.data() + header, size));
  return out;
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& origin) {
  constexpr std::size_t header = sizeof kMagic + 4 + 4 + 8;
  if (bytes.size() < header || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(origin + " is not a Sulci checkpoint (no SULCICKP header)");
  Reader head(bytes, sizeof kMagic, header, origin);
  const auto version = head.get<std::uint32_t>();
  head.get<std::uint32_t>();
  const auto size = head.get<std::uint64_t>();
  if (version < 1 || version > kCheckpointVersion)
    throw CheckpointError(origin + " has checkpoint format version " + std::to_string(version) +
                          "; this build reads versions 1 to " + std::to_string(kCheckpointVersion));
  if (bytes.size() - header < 8 || size > bytes.size() - header - 8)
    throw CheckpointError(origin + " is truncated: " + std::to_string(bytes.size()) +
                          " bytes, expected " + std::to_string(header + size + 8));
  if (bytes.size() != header + size + 8)
    throw CheckpointError(origin + " has " + std::to_string(bytes.size() - header - size - 8) +
                          " unexpected trailing bytes");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + header + size, 8);
  if (stored != fnv1a(bytes.data() + header, size))
    throw CheckpointError(origin + " is corrupt: its checksum does not match its contents");

  Reader r(bytes, header, header + size, origin);
  Checkpoint c;
  const std::string json = r.text(r.get<std::uint64_t>());
  try {
    c.scenario = parse_scenario(json, origin + " (embedded scenario)");
  } catch (const ScenarioError& e) {
    throw CheckpointError(e.what());
  }
  c.state = get_state(r, version, c.scenario, origin);
  if (version >= 3 && r.get<std::uint64_t>() == 1) {
    c.last_good = get_state(r, version, c.scenario, origin);
    if (c.last_good.step > c.state.step)
      throw CheckpointError(origin + " holds a last good state (step " +
                            std::to_string(c.last_good.step) + ") after its state (step " +
                            std::to_string(c.state.step) + ")");
  }
  if (version >= 4) {
    c.has_records = true;
    const auto n = r.get<std::uint64_t>();
    if (n > kMaxRecords)
      throw CheckpointError(origin + " holds " + std::to_string(n) + " records; at most " +
                            std::to_string(kMaxRecords) + " are written");
    for (std::uint64_t i = 0; i < n; ++i) {
      RecordDigest record;
      const auto length = r.get<std::uint64_t>();
      if (length == 0 || length > kMaxRecordName)
        throw CheckpointError(origin + " holds a record name of " + std::to_string(length) +
                              " bytes; allowed 1 to " + std::to_string(kMaxRecordName));
      record.name = r.text(length);
      for (const RecordDigest& seen : c.records)
        if (seen.name == record.name)
          throw CheckpointError(origin + " holds the record \"" + record.name + "\" twice");
      record.count = r.get<std::uint64_t>();
      record.digest = r.get<std::uint64_t>();
      c.records.push_back(record);
    }
  }
  if (!r.at_end()) throw CheckpointError(origin + ": checkpoint payload has unread bytes");
  return c;
}

void save_checkpoint(const std::string& path, const Simulation& sim,
                     const std::vector<RecordDigest>& records) {
  write_file_atomically(path,
                        encode_checkpoint(sim.scenario(), sim.state(), sim.last_good(), records));
}

Checkpoint load_checkpoint(const std::string& path) {
  std::string bytes;
  if (!read_whole_file(path, &bytes))
    throw CheckpointError("cannot open checkpoint \"" + path + "\"");
  return decode_checkpoint(bytes, path);
}

}  // namespace sulci
