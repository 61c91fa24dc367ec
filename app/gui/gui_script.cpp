#include "app/gui/gui_script.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace sulci {

namespace {

struct Arity {
  int min, max;
  int first_number;  ///< arguments from this index on must be numbers (max: none)
};

bool is_number(const std::string& w) {
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  return !w.empty() && end == w.c_str() + w.size() && std::isfinite(v);
}

}  // namespace

bool parse_gui_script(const std::string& text, std::vector<ScriptStep>* steps, std::string* error) {
  static const std::map<std::string, Arity> arity = {
      {"steps", {1, 1, 0}},      {"frames", {1, 1, 0}}, {"lambda", {1, 1, 0}},
      {"lambdas", {2, 2, 0}},    {"field", {1, 1, 1}},  {"view", {1, 1, 1}},
      {"tile", {1, 1, 1}},       {"preset", {1, 1, 0}}, {"ramp", {1, 2, 0}},
      {"cycle", {2, 2, 0}},      {"wait", {0, 0, 0}},   {"mold", {1, 2, 1}},
      {"release", {0, 0, 0}},    {"pause", {0, 0, 0}},  {"run", {0, 0, 0}},
      {"screenshot", {1, 1, 1}}, {"save", {1, 1, 1}},   {"scenario", {1, 1, 1}},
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
    for (int k = a.first_number; k < n; ++k)
      if (!is_number(s.args[std::size_t(k)])) {
        *error =
            "--script: \"" + s.verb + "\" needs a number, not \"" + s.args[std::size_t(k)] + "\"";
        return false;
      }
    if (s.verb == "mold" && s.args[0] != "square" && s.args[0] != "hex") {
      *error = "--script: mold takes square or hex, not \"" + s.args[0] + "\"";
      return false;
    }
    steps->push_back(s);
  }
  return true;
}

}  // namespace sulci
