#include "sim/scenario/physical_units.h"

#include <cmath>

namespace sulci {

PhysicalUnits physical_units(const Scenario& s) {
  const double a = s.mesh.a, K = s.material.K;
  PhysicalUnits u;
  u.thickness = double(s.mesh.nz - 1) * a;
  u.node_mass = a * a * a;
  u.damping = s.dynamics.gamma * u.node_mass;
  u.time_step = s.dynamics.dt_factor * 0.1 * a / std::sqrt(K);
  u.perturbation = s.perturbation.amplitude * a;
  // The supplement's K a^2 is written in units of a (a = 1); K a^3 is the
  // same number there and stays an energy on any lattice, so a layer and its
  // copy scaled by s (a refined one, a < 1) have every energy in the ratio
  // s^3. K a^2 made the penalty 3 times too stiff beside the elastic energy
  // on a lattice refined by 3.
  u.contact_stiffness = K * a * a * a;
  u.contact_range = s.contact.range * a;
  // Skins measured fastest on sulcified states here (0.3 to 0.5 a tried).
  u.contact_skin = 0.4 * a;
  u.contact_near_skin = 0.08 * a;
  u.mold_cell = s.mold.spacing * u.thickness;
  u.mold_depth = s.mold.depth * u.thickness;
  u.mold_width = s.mold.width * a;
  u.mold_stiffness = s.mold.stiffness * K * a;
  return u;
}

}  // namespace sulci
