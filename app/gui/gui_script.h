#pragma once
/// @file gui_script.h
/// A scripted sequence of GUI actions for tests and demos, given as
/// `--script "steps 200; lambda 0.6; pause; screenshot a.png; quit"`, parsed
/// once into typed steps. The verbs, their arguments and the ranges they
/// accept are listed in one table (gui_script.cpp); numbers outside what the
/// window's controls allow, and words that are not among a verb's choices,
/// are refused with the allowed range or words before the window opens.
///
/// steps N (wait until N more steps ran), frames N (wait N frames),
/// reach L (wait until lambda_x is within 0.001 of L), lambda L,
/// lambdas LX LY, preset K (0-based), field stress|height|energy|contact,
/// view oblique|top, tile on|off, ramp TARGET [INCREMENT], cycle TURN TARGET,
/// relax [TOLERANCE], wait (until the protocol the script started last has
/// ended), mold square|hex [SPACING], release, pause, run,
/// range physical|percentile, caption on|off, presentation on|off,
/// record FOLDER|off, movie (encode the recorded frames), dismiss (the
/// errors), report PATH (the window's state as JSON, for tests),
/// screenshot PATH, save PATH (checkpoint), scenario PATH, quit.

#include <string>
#include <vector>

namespace sulci {

enum class ScriptVerb {
  kSteps,
  kFrames,
  kReach,
  kLambda,
  kLambdas,
  kPreset,
  kField,
  kView,
  kTile,
  kRamp,
  kCycle,
  kRelax,
  kWait,
  kMold,
  kRelease,
  kPause,
  kRun,
  kRange,
  kCaption,
  kPresentation,
  kRecord,
  kMovie,
  kDismiss,
  kReport,
  kScreenshot,
  kSave,
  kScenario,
  kQuit,
};

struct ScriptStep {
  ScriptVerb verb = ScriptVerb::kQuit;
  std::string name;             ///< the verb as written
  std::string word;             ///< its word or path ("" if it takes none)
  std::vector<double> numbers;  ///< its numbers, within the controls' ranges
  /// The word is "on" (tile, caption, presentation).
  bool on() const { return word == "on"; }
};

/// Parse a script; false with a message naming the bad command.
bool parse_gui_script(const std::string& text, std::vector<ScriptStep>* steps, std::string* error);

}  // namespace sulci
