#include "sim/contact/mold_stamp.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/periodic.h"

namespace sulci {

namespace {

// Whole unit cells of side `cell` along a box side; at least one.
int cells_along(double box, double cell) {
  return std::max(1, int(std::lround(box / cell)));
}

}  // namespace

MoldGeometry mold_geometry(const Scenario& s) {
  const PhysicalUnits u = physical_units(s);
  return {s.mold.pattern, u.mold_cell, u.mold_depth, u.mold_width, s.mold.arm, u.mold_stiffness};
}

MoldStamp::MoldStamp(const MoldGeometry& spec, const TetMesh& mesh, double top) : mesh_(mesh) {
  const bool hex = spec.pattern == MoldPattern::kHex;
  if (!hex && spec.pattern != MoldPattern::kSquare)
    throw std::invalid_argument("mold.pattern = \"" + mode_name(spec.pattern) +
                                "\" has no stamp: choose \"square\" or \"hex\"");
  top_ = top;
  depth_ = spec.depth;
  width_ = spec.width;
  stiffness_ = spec.stiffness;
  // The unit cell: the whole box unless a spacing is given, then as many
  // whole cells as fit, stretched to close across the seam.
  const double aspect = hex ? std::sqrt(3.0) : 1.0;
  if (spec.cell > 0.0) {
    cells_x_ = cells_along(mesh.box_x, spec.cell);
    cells_y_ = cells_along(mesh.box_y, aspect * spec.cell);
  }
  const double px = mesh.box_x / cells_x_, py = mesh.box_y / cells_y_;
  if (std::min(px, py / aspect) < 4.0 * width_)
    throw std::invalid_argument(
        "the mold's unit cell (" + std::string(spec.cell > 0.0 ? "mold.spacing" : "the whole box") +
        ") is " + std::to_string(std::min(px, py / aspect)) +
        " wide, too narrow for its ridges: allowed a cell at least 4 ridge half-widths (4 x "
        "mold.width = " +
        std::to_string(4.0 * width_) + ") wide; widen the cell or narrow mold.width");
  // Arms reach `arm` of the way to where neighbouring features meet: the
  // middle of the next I (half a square cell) or the centre of the triangle
  // of Y's (a_h / sqrt 3).
  const double arm = spec.arm * (hex ? px / std::sqrt(3.0) : 0.5 * px);
  for (int cy = 0; cy < cells_y_; ++cy)
    for (int cx = 0; cx < cells_x_; ++cx) {
      const Eigen::Vector2d o(cx * px, cy * py);
      if (!hex) {
        // Horizontal I's at (1/4, 1/4) and (3/4, 3/4) of the cell, vertical ones at the other two.
        for (int q = 0; q < 4; ++q) {
          const Eigen::Vector2d c =
              o + Eigen::Vector2d((q % 2 ? 0.75 : 0.25) * px, (q / 2 ? 0.75 : 0.25) * py);
          const bool horizontal = (q % 2) == (q / 2);
          const Eigen::Vector2d d =
              horizontal ? Eigen::Vector2d(arm, 0) : Eigen::Vector2d(0, arm * py / px);
          segments_.push_back({c - d, c + d});
        }
      } else {
        // Two Y's per cell; arms at 90, 210 and 330 degrees.
        for (int q = 0; q < 2; ++q) {
          const Eigen::Vector2d c =
              o + Eigen::Vector2d((0.25 + 0.5 * q) * px, (0.25 + 0.5 * q) * py);
          for (int k = 0; k < 3; ++k) {
            const double angle = M_PI / 2 + k * 2 * M_PI / 3;
            segments_.push_back(
                {c,
                 c + arm * Eigen::Vector2d(std::cos(angle), std::sin(angle) * py / (aspect * px))});
          }
        }
      }
    }
}

double MoldStamp::underside(double x, double y, Eigen::Vector2d* grad) const {
  // Distance to the nearest ridge line through the nearest periodic image.
  double best = width_;
  Eigen::Vector2d away = Eigen::Vector2d::Zero();
  for (const MoldSegment& s : segments_) {
    const Eigen::Vector2d mid = 0.5 * (s.p + s.q);
    Eigen::Vector2d r(x - mid.x(), y - mid.y());
    r.x() -= mesh_.box_x * nearest_periods(r.x(), mesh_.box_x);
    r.y() -= mesh_.box_y * nearest_periods(r.y(), mesh_.box_y);
    const Eigen::Vector2d e = s.q - s.p;
    const Eigen::Vector2d from_p = r + 0.5 * e;
    const double t = std::clamp(from_p.dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d d = from_p - t * e;
    const double dist = d.norm();
    if (dist < best) {
      best = dist;
      away = dist > 0.0 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d::Zero();
    }
  }
  // A knife-edge ridge: a sharp imprint locks in the pattern's topology.
  const double depth = depth_ * pressed_;
  if (grad)
    *grad = best < width_ ? Eigen::Vector2d(depth / width_ * away) : Eigen::Vector2d::Zero();
  return top_ - depth * std::max(0.0, 1.0 - best / width_);
}

double MoldStamp::add_forces(const double* x, double* f) const {
  double energy = 0.0;
  for (int n = mesh_.first_surface_node(); n < mesh_.num_nodes(); ++n) {
    const double* p = x + 3 * std::size_t(n);
    Eigen::Vector2d grad;
    const double gap = p[2] - underside(p[0], p[1], &grad);
    if (gap <= 0.0) continue;
    energy += 0.5 * stiffness_ * gap * gap;
    double* fn = f + 3 * std::size_t(n);
    fn[0] += stiffness_ * gap * grad.x();
    fn[1] += stiffness_ * gap * grad.y();
    fn[2] -= stiffness_ * gap;
  }
  return energy;
}

void MoldStamp::hessian_blocks(const double* x, std::vector<double>& blocks) const {
  const int first = mesh_.first_surface_node();
  blocks.assign(9 * std::size_t(mesh_.num_nodes() - first), 0.0);
  for (int n = first; n < mesh_.num_nodes(); ++n) {
    const double* p = x + 3 * std::size_t(n);
    Eigen::Vector2d grad;
    if (!(p[2] - underside(p[0], p[1], &grad) > 0.0)) continue;
    const Eigen::Vector3d g(-grad.x(), -grad.y(), 1.0);
    double* b = blocks.data() + 9 * std::size_t(n - first);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b[3 * r + c] = stiffness_ * g[r] * g[c];
  }
}

}  // namespace sulci
