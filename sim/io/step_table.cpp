#include "sim/io/step_table.h"

#include <cstdlib>

#include "common/atomic_file.h"

namespace sulci {

std::string StepTable::text() const {
  std::string out = header_ + "\n";
  for (const auto& r : rows_) out += r + "\n";
  return out;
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
  while (++pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string row =
        text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    char* after = nullptr;
    const long long step = std::strtoll(row.c_str(), &after, 10);
    if (row.empty() || after == row.c_str() || *after != ',') {
      *error = "row \"" + row.substr(0, 40) + "\" does not start with a step";
      return false;
    }
    if (step > up_to_step) break;
    rows_.push_back(row);
    if (end == std::string::npos) break;
    pos = end;
  }
  return true;
}

void StepTable::write(const std::string& path) const {
  write_file_atomically(path, text());
}

}  // namespace sulci
