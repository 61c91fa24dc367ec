#include "sim/energy_log.h"

#include <cstdio>
#include <cstdlib>

#include "sim/atomic_file.h"

namespace sulci {

std::string EnergyLog::header() {
  return "step,time,lambda_x,lambda_y,energy,energy_ref,kinetic,residual,inverted,contact_energy,contacts,dt,recoveries";
}

std::string EnergyLog::format_row(const Diagnostics& d) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%.17g,%lld,%.17g,%lld",
                static_cast<long long>(d.step), d.time, d.lambda_x, d.lambda_y, d.energy,
                d.energy_ref, d.kinetic, d.residual, static_cast<long long>(d.inverted), d.contact_energy,
                static_cast<long long>(d.contacts), d.dt, static_cast<long long>(d.recoveries));
  return buf;
}

std::string EnergyLog::text() const {
  std::string out = header() + "\n";
  for (const auto& r : rows_) out += r + "\n";
  return out;
}

bool EnergyLog::parse(const std::string& text, std::int64_t up_to_step, std::string* error) {
  rows_.clear();
  std::size_t pos = text.find('\n');
  if (pos == std::string::npos || text.substr(0, pos) != header()) {
    *error = "the header is not \"" + header() + "\"";
    return false;
  }
  while (++pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string row = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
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

void EnergyLog::write(const std::string& path) const { write_file_atomically(path, text()); }

}  // namespace sulci
