#pragma once
/// @file mold_stamp.h
/// The mold of the paper's Fig. 2: a rigid stamp, flat where it touches the
/// compressed layer's top, with knife-edge ridges (depth D (1 - d/w) at
/// distance d < w from a line) along the lines of an ordered sulcus pattern.
/// The ridges are lowered gradually (set_pressed) so no element is
/// crushed by a sudden indentation. Surface nodes above the stamp's underside are
/// pushed out by a one-sided penalty E = k/2 (z - z_s(x, y))^2, so the
/// ridges indent the surface along the pattern's lines while the flat
/// part keeps the rest from folding; released, the indentations close into
/// sulci and, the transition being hysteretic, the pattern persists.
///
/// Patterns, each repeating over a whole number of unit cells that fit the
/// periodic box:
/// - "square": a cell of side a_s with two horizontal and two vertical I's
///   of alternating orientation on a square lattice of spacing a_s / 2;
/// - "hex": Y's with arms at 120 degrees on a triangular lattice of
///   spacing a_h, in a rectangular cell a_h x sqrt(3) a_h holding two.

#include <Eigen/Core>
#include <vector>

#include "sim/mesh/tet_mesh.h"
#include "sim/scenario/physical_units.h"
#include "sim/scenario/scenario.h"

namespace sulci {

/// The stamp's shape in the simulation's units (sim/scenario/physical_units.h
/// converts mold.*): the pattern, the unit-cell side (0: the whole box), the
/// ridges' depth and half-width, the arm fraction and the penalty stiffness.
struct MoldGeometry {
  MoldPattern pattern = MoldPattern::kHex;
  double cell = 0.0, depth = 0.0, width = 1.0, arm = 0.5, stiffness = 1.0;
};

/// The scenario's mold in the simulation's units.
MoldGeometry mold_geometry(const Scenario& s);

/// A straight ridge line in the plane of the box.
struct MoldSegment {
  Eigen::Vector2d p, q;
};

class MoldStamp {
 public:
  /// The stamp of `geometry` over `mesh`'s box, its flat underside at height
  /// `top` (the compressed layer's top). Throws std::invalid_argument for
  /// pattern none or a cell the box cannot hold.
  MoldStamp(const MoldGeometry& geometry, const TetMesh& mesh, double top);

  /// Height of the stamp's underside at (x, y); its gradient into `grad`.
  double underside(double x, double y, Eigen::Vector2d* grad) const;

  /// Adds the stamp's forces on the surface nodes (exactly -dE/dx) and
  /// returns its energy E. Serial in node order: the same bits on any thread count.
  double add_forces(const double* x, double* f) const;

  /// Per surface node (n - first_surface_node), the 3 x 3 block k g g^T
  /// (row-major) of the penalty's Gauss-Newton Hessian, g the gradient of
  /// the gap z - z_s: exact on the flat part and along straight ridges, it
  /// leaves out only the curvature of the gap around the ridges' ends.
  void hessian_blocks(const double* x, std::vector<double>& blocks) const;

  /// How far the ridges are lowered, 0 (touching the flat top) to 1 (full depth).
  void set_pressed(double fraction) { pressed_ = fraction; }
  double pressed() const { return pressed_; }
  /// Height of the stamp's flat underside.
  double top() const { return top_; }

  const std::vector<MoldSegment>& segments() const { return segments_; }
  /// Unit cells along x and y that the box holds.
  int cells_x() const { return cells_x_; }
  int cells_y() const { return cells_y_; }

 private:
  const TetMesh& mesh_;
  std::vector<MoldSegment> segments_;
  double top_ = 0.0, depth_ = 0.0, width_ = 1.0, stiffness_ = 1.0, pressed_ = 1.0;
  int cells_x_ = 1, cells_y_ = 1;
};

}  // namespace sulci
