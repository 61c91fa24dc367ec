#pragma once
/// @file cli_checks.h
/// Checks on command-line values that CLI11's own conversions let through.

#include <CLI/CLI.hpp>
#include <string>

namespace sulci {

/// An integer written in decimal: "0100" (octal to CLI11) and "0x10" (hex)
/// are refused, so a number means what it reads as.
inline CLI::Validator decimal_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t at = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
        if (at == text.size() || text.find_first_not_of("0123456789", at) != std::string::npos)
          return "\"" + text + "\" is not a decimal integer";
        if (text.size() - at > 1 && text[at] == '0')
          return "\"" + text + "\" has a leading zero; allowed: a decimal integer such as 100";
        return "";
      },
      "DECIMAL");
}

}  // namespace sulci
