#include "app/gui/gui_script.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sulci {

namespace {

// One verb: its arguments (an optional leading word, then numbers) and what
// they may be, as the window's controls allow them.
struct VerbSpec {
  const char* name;
  ScriptVerb verb;
  bool word;                         ///< the first argument is a word (a choice or a path)
  std::vector<std::string> choices;  ///< the word's allowed values (empty: any, a path)
  int min_numbers = 0, max_numbers = 0;
  double lo = -HUGE_VAL, hi = HUGE_VAL;  ///< the numbers' range
  bool whole = false;                    ///< integers only
  int ranged = 2;                        ///< how many leading numbers the range applies to
};

// Every verb in one place. Stretches span the lambda slider (0.3 to 1),
// counts are whole.
const std::vector<VerbSpec>& verbs() {
  using V = ScriptVerb;
  static const std::vector<VerbSpec> all = {
      {"steps", V::kSteps, false, {}, 1, 1, 1, 1e9, true},
      {"frames", V::kFrames, false, {}, 1, 1, 1, 1e6, true},
      {"reach", V::kReach, false, {}, 1, 1, 0.3, 1.0},
      {"lambda", V::kLambda, false, {}, 1, 1, 0.3, 1.0},
      {"lambdas", V::kLambdas, false, {}, 2, 2, 0.3, 1.0},
      {"preset", V::kPreset, false, {}, 1, 1, 0, 99, true},
      {"field", V::kField, true, {"stress", "height", "energy", "contact"}},
      {"view", V::kView, true, {"oblique", "top"}},
      {"tile", V::kTile, true, {"on", "off"}},
      {"ramp", V::kRamp, false, {}, 1, 2, 0.3, 1.0, false, 1},  // ramp TARGET [INCREMENT]
      {"cycle", V::kCycle, false, {}, 2, 2, 0.3, 1.0},          // cycle TURN TARGET
      {"relax", V::kRelax, false, {}, 0, 1, 1e-12, 1.0},        // relax [TOLERANCE]: Newton
      {"wait", V::kWait, false, {}},
      {"mold", V::kMold, true, {"square", "hex"}, 0, 1, 0.0, 6.0},  // mold PATTERN [SPACING / h]
      {"release", V::kRelease, false, {}},
      {"pause", V::kPause, false, {}},
      {"run", V::kRun, false, {}},
      {"range", V::kRange, true, {"physical", "percentile"}},
      {"caption", V::kCaption, true, {"on", "off"}},
      {"presentation", V::kPresentation, true, {"on", "off"}},
      {"record", V::kRecord, true, {}},  // record FOLDER, or record off
      {"movie", V::kMovie, false, {}},
      {"dismiss", V::kDismiss, false, {}},
      {"report", V::kReport, true, {}},
      {"screenshot", V::kScreenshot, true, {}},
      {"save", V::kSave, true, {}},
      {"scenario", V::kScenario, true, {}},
      {"quit", V::kQuit, false, {}}};
  return all;
}

bool is_number(const std::string& w) {
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  return !w.empty() && end == w.c_str() + w.size() && std::isfinite(v);
}

std::string one_of(const std::vector<std::string>& words) {
  std::string list;
  for (std::size_t k = 0; k < words.size(); ++k)
    list += (k == 0 ? "" : k + 1 == words.size() ? " or " : ", ") + words[k];
  return list;
}

}  // namespace

bool parse_gui_script(const std::string& text, std::vector<ScriptStep>* steps, std::string* error) {
  std::stringstream all(text);
  std::string part;
  while (std::getline(all, part, ';')) {
    std::stringstream in(part);
    ScriptStep s;
    if (!(in >> s.name)) continue;
    std::vector<std::string> args;
    for (std::string w; in >> w;) args.push_back(w);
    const auto& table = verbs();
    const auto spec = std::find_if(table.begin(), table.end(),
                                   [&](const VerbSpec& v) { return s.name == v.name; });
    if (spec == table.end()) {
      *error = "--script: unknown command \"" + s.name + "\"";
      return false;
    }
    const VerbSpec& a = *spec;
    s.verb = a.verb;
    const int words = a.word ? 1 : 0, n = int(args.size());
    if (n < words + a.min_numbers || n > words + a.max_numbers) {
      const int lo = words + a.min_numbers, hi = words + a.max_numbers;
      *error = "--script: \"" + s.name + "\" takes " + std::to_string(lo) +
               (hi > lo ? " to " + std::to_string(hi) : "") + " argument(s)";
      return false;
    }
    if (a.word) {
      s.word = args[0];
      if (!a.choices.empty() &&
          std::find(a.choices.begin(), a.choices.end(), s.word) == a.choices.end()) {
        *error = "--script: " + s.name + " takes " + one_of(a.choices) + ", not \"" + s.word + "\"";
        return false;
      }
    }
    for (int k = words; k < n; ++k) {
      const std::string& w = args[std::size_t(k)];
      if (!is_number(w)) {
        *error = "--script: \"" + s.name + "\" needs a number, not \"" + w + "\"";
        return false;
      }
      const double v = std::strtod(w.c_str(), nullptr);
      const int index = k - words;
      if (a.verb == ScriptVerb::kRamp && index == 1 && !(v > 0.0 && v <= 1.0)) {
        *error = "--script: ramp increment " + w + " is out of range: allowed (0, 1]";
        return false;
      }
      if (index < a.ranged && (v < a.lo || v > a.hi || (a.whole && v != std::floor(v)))) {
        std::ostringstream range;
        range << "--script: " << s.name << " " << w << " is out of range: allowed "
              << (a.whole ? "whole numbers " : "") << a.lo << " to " << a.hi;
        *error = range.str();
        return false;
      }
      s.numbers.push_back(v);
    }
    steps->push_back(s);
  }
  return true;
}

}  // namespace sulci
