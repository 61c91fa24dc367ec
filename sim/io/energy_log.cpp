#include "sim/io/energy_log.h"

#include <cstdio>

namespace sulci {

std::string EnergyLog::header() {
  return "step,time,lambda_x,lambda_y,energy,energy_ref,kinetic,residual,inverted,contact_energy,"
         "contacts,dt,recoveries,sulci_I,sulci_Y,networks,junctions";
}

std::string EnergyLog::format_row(const Diagnostics& d) {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%.17g,%lld,%.17g,%lld,%d,%d,%d,%d",
      static_cast<long long>(d.step), d.time, d.lambda_x, d.lambda_y, d.energy, d.energy_ref,
      d.kinetic, d.residual, static_cast<long long>(d.inverted), d.contact_energy,
      static_cast<long long>(d.contacts), d.dt, static_cast<long long>(d.recoveries), d.sulci.I,
      d.sulci.Y, d.sulci.networks, d.sulci.junctions);
  return buf;
}

}  // namespace sulci
