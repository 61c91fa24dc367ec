#pragma once
/// @file gui_script.h
/// A scripted sequence of GUI actions for tests and demos, given as
/// `--script "steps 200; lambda 0.6; pause; screenshot a.png; quit"`.
/// Commands: steps N (wait until N more steps ran), frames N (wait N
/// frames), lambda L, lambdas LX LY, preset K (0-based), field NAME, view oblique|top, tile on|off,
/// ramp TARGET [INCREMENT], cycle TURN TARGET, wait (until the protocol the
/// script started last has ended), mold square|hex [SPACING], release,
/// pause, run, screenshot PATH, save PATH (checkpoint), scenario PATH,
/// range physical|percentile, caption on|off, presentation on|off,
/// record FOLDER|off, movie (encode the recorded frames), dismiss (the
/// errors), report PATH (the window's state as JSON, for tests), quit.
/// Numbers outside what the window's controls allow, and words that are not
/// among a verb's choices, are refused with the allowed range or words.

#include <string>
#include <vector>

namespace sulci {

struct ScriptStep {
  std::string verb;
  std::vector<std::string> args;
};

/// Parse a script; false with a message naming the bad command.
bool parse_gui_script(const std::string& text, std::vector<ScriptStep>* steps, std::string* error);

}  // namespace sulci
