#pragma once
/// @file modes.h
/// The scenario's modes as typed enumerations. Their names appear only where
/// scenarios are read and written (sim/scenario/scenario.cpp) and where a
/// person reads them (messages, the window): everything else compares enums.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace sulci {

/// Element layout of the layer.
enum class MeshKind { kRect, kHex };
/// How the steps move the nodes.
enum class Integrator { kDamped, kFire, kNewton };
/// The minimiser of one protocol stage: the scenario's dynamics.integrator, or its own.
enum class StageIntegrator { kSame, kDamped, kFire, kNewton };
/// Which force pass the steps use.
enum class ForceKernel { kReference, kFast, kAuto };
/// The ordered pattern a mold imprints.
enum class MoldPattern { kNone, kSquare, kHex };
/// What a run does (sim/protocol/protocol_runner.h).
enum class ProtocolKind { kSteps, kRelax, kRamp, kCycle, kMold };

/// The names of a mode's values, indexed by the value: the words of scenario files.
template <class Mode>
struct ModeNames;
template <>
struct ModeNames<MeshKind> {
  static constexpr std::array<std::string_view, 2> names{"rect", "hex"};
};
template <>
struct ModeNames<Integrator> {
  static constexpr std::array<std::string_view, 3> names{"damped", "fire", "newton"};
};
template <>
struct ModeNames<StageIntegrator> {
  static constexpr std::array<std::string_view, 4> names{"same", "damped", "fire", "newton"};
};
template <>
struct ModeNames<ForceKernel> {
  static constexpr std::array<std::string_view, 3> names{"reference", "fast", "auto"};
};
template <>
struct ModeNames<MoldPattern> {
  static constexpr std::array<std::string_view, 3> names{"none", "square", "hex"};
};
template <>
struct ModeNames<ProtocolKind> {
  static constexpr std::array<std::string_view, 5> names{"steps", "relax", "ramp", "cycle", "mold"};
};

/// The scenario-file word of a mode value.
template <class Mode>
std::string mode_name(Mode m) {
  return std::string(ModeNames<Mode>::names[std::size_t(m)]);
}

/// The mode value named by a scenario-file word, or nothing.
template <class Mode>
std::optional<Mode> parse_mode(std::string_view word) {
  const auto& names = ModeNames<Mode>::names;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == word) return Mode(i);
  return std::nullopt;
}

}  // namespace sulci
