#include "sim/io/checkpoint.h"

#include <cstdint>
#include <cstring>

#include "common/atomic_file.h"

namespace sulci {

namespace {

constexpr char kMagic[8] = {'S', 'U', 'L', 'C', 'I', 'C', 'K', 'P'};

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ull;
  }
  return h;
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

std::string encode_checkpoint(const Scenario& scenario, const DynamicState& state) {
  std::string payload;
  const std::string json = to_json(scenario);
  put(payload, std::uint64_t(json.size()));
  payload += json;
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
  put(payload, std::uint64_t(state.x.size()));
  payload.append(reinterpret_cast<const char*>(state.x.data()), state.x.size() * sizeof(double));
  payload.append(reinterpret_cast<const char*>(state.v.data()), state.v.size() * sizeof(double));

  std::string out(kMagic, sizeof kMagic);
  put(out, std::uint32_t(kCheckpointVersion));
  put(out, std::uint32_t(0));
  put(out, std::uint64_t(payload.size()));
  out += payload;
  put(out, fnv1a(payload.data(), payload.size()));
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
  if (version != kCheckpointVersion && version != 1)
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
  c.state.step = r.get<std::int64_t>();
  c.state.time = r.get<double>();
  c.state.lambda_x = r.get<double>();
  c.state.lambda_y = r.get<double>();
  c.state.dt_scale = r.get<double>();
  c.state.recoveries = r.get<std::int64_t>();
  c.state.fire_dt_ratio = r.get<double>();
  c.state.fire_alpha = r.get<double>();
  c.state.fire_positive_steps = r.get<std::int64_t>();
  // Version 2 added where a protocol stands; version 1 runs were plain steps.
  if (version >= 2) {
    c.state.protocol_stage = r.get<std::int64_t>();
    c.state.protocol_stage_steps = r.get<std::int64_t>();
    const auto pressed = r.get<std::int64_t>();
    if (c.state.protocol_stage < 0 || c.state.protocol_stage_steps < 0 ||
        (pressed != 0 && pressed != 1))
      throw CheckpointError(origin + " holds an invalid protocol position");
    c.state.mold_pressed = pressed == 1;
    c.state.mold_depth = r.get<double>();
    if (!(c.state.mold_depth >= 0.0 && c.state.mold_depth <= 1.0))
      throw CheckpointError(origin + " holds an invalid mold depth");
  }
  if (!(c.state.dt_scale > 0.0 && c.state.dt_scale <= 1.0))
    throw CheckpointError(origin + " holds an invalid time-step scale " +
                          std::to_string(c.state.dt_scale));
  const auto n = r.get<std::uint64_t>();
  const std::uint64_t expected =
      3ull * std::uint64_t(c.scenario.mesh.nx * c.scenario.mesh.ny * c.scenario.mesh.nz);
  if (n != expected)
    throw CheckpointError(origin + " holds " + std::to_string(n) +
                          " coordinates but its mesh needs " + std::to_string(expected));
  r.need(2 * n * sizeof(double));
  c.state.x.resize(n);
  c.state.v.resize(n);
  r.doubles(c.state.x.data(), n);
  r.doubles(c.state.v.data(), n);
  return c;
}

void save_checkpoint(const std::string& path, const Simulation& sim) {
  write_file_atomically(path, encode_checkpoint(sim.scenario(), sim.state()));
}

Checkpoint load_checkpoint(const std::string& path) {
  std::string bytes;
  if (!read_whole_file(path, &bytes))
    throw CheckpointError("cannot open checkpoint \"" + path + "\"");
  return decode_checkpoint(bytes, path);
}

}  // namespace sulci
