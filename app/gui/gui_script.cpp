#include "app/gui/gui_script.h"

#include <map>
#include <sstream>

namespace sulci {

bool parse_gui_script(const std::string& text, std::vector<ScriptStep>* steps, std::string* error) {
  static const std::map<std::string, int> arity = {
      {"steps", 1}, {"frames", 1}, {"lambda", 1}, {"lambdas", 2}, {"field", 1},      {"view", 1},  {"tile", 1},
      {"preset", 1}, {"pause", 0}, {"run", 0},    {"screenshot", 1}, {"save", 1}, {"scenario", 1}, {"quit", 0}};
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
    if (int(s.args.size()) != it->second) {
      *error = "--script: \"" + s.verb + "\" takes " + std::to_string(it->second) + " argument(s)";
      return false;
    }
    steps->push_back(s);
  }
  return true;
}

}  // namespace sulci
