#include "sim/io/step_table.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "common/atomic_file.h"
#include "common/digest.h"

namespace sulci {

std::string StepTable::text() const {
  std::string out = header_ + "\n";
  for (const auto& r : rows_) out += r + "\n";
  return out;
}

std::uint64_t StepTable::digest() const {
  std::uint64_t h = kDigestStart;
  for (const auto& r : rows_) h = digest_bytes("\n", digest_bytes(r, h));
  return h;
}

void StepTable::truncate_after(std::int64_t step) {
  while (!rows_.empty() && std::strtoll(rows_.back().c_str(), nullptr, 10) > step) rows_.pop_back();
}

bool StepTable::parse(const std::string& text, std::int64_t up_to_step, std::string* error) {
  rows_.clear();
  std::size_t pos = text.find('\n');
  if (pos == std::string::npos || text.substr(0, pos) != header_) {
    *error = "the header is not \"" + header_ + "\"";
    return false;
  }
  // Rows as this program writes them: the header's number of fields, each a
  // finite number or a word, steps rising. A row cut short, spliced or
  // edited is refused with its line.
  std::size_t fields = 1;
  for (const char ch : header_) fields += ch == ',';
  long long previous = -1;
  std::int64_t line = 1;
  while (++pos < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {
      *error = "line " + std::to_string(line) + " is cut short (no end of line)";
      return false;
    }
    const std::string row = text.substr(pos, end - pos);
    const std::string where = "line " + std::to_string(line) + " (\"" + row.substr(0, 40) + "\")";
    char* after = nullptr;
    const long long step = std::strtoll(row.c_str(), &after, 10);
    if (row.empty() || after == row.c_str() || *after != ',') {
      *error = where + " does not start with a step";
      return false;
    }
    std::size_t n = 1, start = 0;
    for (std::size_t k = 0; k <= row.size(); ++k) {
      if (k < row.size() && row[k] != ',') continue;
      const std::string field = row.substr(start, k - start);
      char* stop = nullptr;
      const double v = std::strtod(field.c_str(), &stop);
      const bool number = stop != field.c_str() && *stop == '\0';
      const bool word = !field.empty() && std::isalpha(static_cast<unsigned char>(field[0]));
      if (field.empty() || (number && !std::isfinite(v)) || (!number && !word)) {
        *error = where + " has a field that is not a finite number: \"" + field + "\"";
        return false;
      }
      n += k < row.size();
      start = k + 1;
    }
    if (n != fields) {
      *error =
          where + " has " + std::to_string(n) + " fields; the header has " + std::to_string(fields);
      return false;
    }
    if (step <= previous) {
      *error = where + " does not follow step " + std::to_string(previous) + " (rows out of order)";
      return false;
    }
    previous = step;
    if (step > up_to_step) break;
    rows_.push_back(row);
    pos = end;
  }
  return true;
}

std::int64_t StepTable::last_step() const {
  return rows_.empty() ? -1 : std::strtoll(rows_.back().c_str(), nullptr, 10);
}

void StepTable::write(const std::string& path) const {
  write_file_atomically(path, text());
}

}  // namespace sulci
