#pragma once
/// @file strict_json.h
/// JSON text parsed with no ambiguity: an object that names a key twice is
/// refused (nlohmann's parser alone would keep the last one silently).
/// Internal to sim: only its .cpp files include nlohmann-json.

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sulci {

/// Parse `text`; throws ScenarioError naming `origin` for a repeated key,
/// and lets nlohmann's parse errors through.
template <class Json>
Json parse_json_without_repeated_keys(const std::string& text, const std::string& origin) {
  std::vector<std::set<std::string>> keys;  // one set per open object
  auto check = [&](int, typename Json::parse_event_t event, Json& parsed) {
    using E = typename Json::parse_event_t;
    if (event == E::object_start) keys.emplace_back();
    if (event == E::object_end && !keys.empty()) keys.pop_back();
    if (event == E::key && !keys.empty()) {
      const std::string key = parsed.template get<std::string>();
      if (!keys.back().insert(key).second)
        throw ScenarioError(origin + ": the key \"" + key +
                            "\" appears twice in one object; allowed: each key once");
    }
    return true;
  };
  return Json::parse(text, check);
}

}  // namespace sulci
