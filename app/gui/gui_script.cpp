#include "app/gui/gui_script.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace sulci {

namespace {

struct Arity {
  int min, max;
  int first_number;  ///< arguments from this index on must be numbers (max: none)
  /// The numbers' allowed range, as the window's controls allow them;
  /// `whole`: integers only.
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool whole = false;
  int ranged = 2;  ///< how many leading numbers the range applies to
};

bool is_number(const std::string& w) {
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  return !w.empty() && end == w.c_str() + w.size() && std::isfinite(v);
}

}  // namespace

bool parse_gui_script(const std::string& text, std::vector<ScriptStep>* steps, std::string* error) {
  // The stretches span the lambda slider (0.3 to 1), the counts are whole.
  static const std::map<std::string, Arity> arity = {
      {"steps", {1, 1, 0, 1, 1e9, true}},
      {"frames", {1, 1, 0, 1, 1e6, true}},
      {"lambda", {1, 1, 0, 0.3, 1.0}},
      {"lambdas", {2, 2, 0, 0.3, 1.0}},
      {"field", {1, 1, 1}},
      {"view", {1, 1, 1}},
      {"tile", {1, 1, 1}},
      {"preset", {1, 1, 0, 0, 99, true}},
      {"ramp", {1, 2, 0, 0.3, 1.0, false, 1}},  // ramp TARGET [INCREMENT]
      {"cycle", {2, 2, 0, 0.3, 1.0}},
      {"relax", {0, 1, 0, 1e-12, 1.0}},  // relax [TOLERANCE]: the Relax button (Newton)
      {"wait", {0, 0, 0}},
      {"mold", {1, 2, 1}},
      {"release", {0, 0, 0}},
      {"pause", {0, 0, 0}},
      {"run", {0, 0, 0}},
      {"range", {1, 1, 1}},         // range physical|percentile: the colour range's kind
      {"caption", {1, 1, 1}},       // caption on|off
      {"presentation", {1, 1, 1}},  // presentation on|off: large font, plain panel
      {"record", {1, 1, 1}},        // record FOLDER|off: frame recording
      {"movie", {0, 0, 0}},         // the Make movie button (after recording)
      {"dismiss", {0, 0, 0}},       // dismiss every error in the message area
      {"report", {1, 1, 1}},        // report PATH: the window's state as JSON
      {"screenshot", {1, 1, 1}},
      {"save", {1, 1, 1}},
      {"scenario", {1, 1, 1}},
      {"quit", {0, 0, 0}}};
  std::stringstream all(text);
  std::string part;
  while (std::getline(all, part, ';')) {
    std::stringstream words(part);
    ScriptStep s;
    if (!(words >> s.verb)) continue;
    for (std::string w; words >> w;) s.args.push_back(w);
    const auto it = arity.find(s.verb);
    if (it == arity.end()) {
      *error = "--script: unknown command \"" + s.verb + "\"";
      return false;
    }
    const Arity& a = it->second;
    const int n = int(s.args.size());
    if (n < a.min || n > a.max) {
      *error = "--script: \"" + s.verb + "\" takes " + std::to_string(a.min) +
               (a.max > a.min ? " to " + std::to_string(a.max) : "") + " argument(s)";
      return false;
    }
    for (int k = a.first_number; k < n; ++k) {
      const std::string& w = s.args[std::size_t(k)];
      if (!is_number(w)) {
        *error = "--script: \"" + s.verb + "\" needs a number, not \"" + w + "\"";
        return false;
      }
      const double v = std::strtod(w.c_str(), nullptr);
      if (s.verb == "ramp" && k == 1 && !(v > 0.0 && v <= 1.0)) {
        *error = "--script: ramp increment " + w + " is out of range: allowed (0, 1]";
        return false;
      }
      if (k - a.first_number < a.ranged &&
          (v < a.lo || v > a.hi || (a.whole && v != std::floor(v)))) {
        std::ostringstream range;
        range << "--script: " << s.verb << " " << w << " is out of range: allowed "
              << (a.whole ? "whole numbers " : "") << a.lo << " to " << a.hi;
        *error = range.str();
        return false;
      }
    }
    // Verbs whose first word is one of a few, as the window's choices.
    static const std::map<std::string, std::vector<std::string>> choices = {
        {"mold", {"square", "hex"}},           {"field", {"stress", "height", "energy", "contact"}},
        {"view", {"oblique", "top"}},          {"tile", {"on", "off"}},
        {"range", {"physical", "percentile"}}, {"caption", {"on", "off"}},
        {"presentation", {"on", "off"}}};
    if (const auto w = choices.find(s.verb); w != choices.end()) {
      const auto& allowed = w->second;
      if (std::find(allowed.begin(), allowed.end(), s.args[0]) == allowed.end()) {
        std::string list;
        for (std::size_t k = 0; k < allowed.size(); ++k)
          list += (k == 0 ? "" : k + 1 == allowed.size() ? " or " : ", ") + allowed[k];
        *error = "--script: " + s.verb + " takes " + list + ", not \"" + s.args[0] + "\"";
        return false;
      }
    }
    steps->push_back(s);
  }
  return true;
}

}  // namespace sulci
