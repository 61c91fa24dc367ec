#include "sim/mesh/layer_mesh.h"

#include <cmath>

namespace sulci {

void layer_box(const MeshSpec& spec, double* box_x, double* box_y) {
  const double h = double(spec.nz - 1) * spec.a;
  const bool hex = spec.kind == MeshKind::kHex;
  *box_x = spec.side_x > 0.0 ? spec.side_x * h : double(spec.nx) * spec.a;
  *box_y = spec.side_y > 0.0 ? spec.side_y * h
                             : double(spec.ny) * spec.a * (hex ? std::sqrt(3.0) / 2.0 : 1.0);
}

TetMesh build_layer_mesh(const MeshSpec& spec) {
  double bx = 0.0, by = 0.0;
  layer_box(spec, &bx, &by);
  if (spec.kind == MeshKind::kHex)
    return build_hex_prism_lattice(int(spec.nx), int(spec.ny), int(spec.nz), spec.a, bx, by);
  return build_rect_lattice(int(spec.nx), int(spec.ny), int(spec.nz), spec.a, bx, by);
}

int tets_per_cell(const MeshSpec& spec) {
  return spec.kind == MeshKind::kHex ? 6 : 5;
}

}  // namespace sulci
