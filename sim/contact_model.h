#pragma once
/// @file contact_model.h
/// Self-avoidance of the free surface (supplement, "Self-avoidance of the
/// surface"): vertex-triangle and edge-edge pairs closer than the contact
/// range d_c carry the energy K a^2 ((d_c - d)/d_c)^2. Candidate pairs (closer
/// than d_c + skin) come from a uniform grid of the features' boxes; they
/// are rebuilt only when the two largest node
/// displacements since the build (less the mean) sum past the skin. Each
/// step evaluates only the candidates that were within range + near skin
/// when that short list was last picked, by the same test. Pairs
/// are evaluated in a fixed order, so forces are the same bits with any
/// thread count.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/tet_mesh.h"

namespace sulci {

/// An edge of the surface triangulation (image bits as for triangles).
struct SurfaceEdge {
  std::array<std::int32_t, 2> node;
  std::uint8_t image;
};

/// Stiffness and range of the contact penalty.
struct ContactParams {
  double stiffness = 30.0;   ///< K a^2, the energy at zero separation
  double range = 1.0 / 3.0;  ///< d_c, absolute length
  double skin = 0.25;        ///< extra candidate distance, absolute length
  double near_skin = 0.08;   ///< extra distance of the pairs evaluated each step
};

/// What a contact evaluation reports.
struct ContactTally {
  double energy = 0.0;
  std::int64_t contacts = 0;  ///< pairs closer than the range
};

/// The penalty K a^2 ((d_c - d)/d_c)^2 for d < d_c, else 0. Sets
/// `magnitude` = -dE/dd >= 0.
double contact_penalty(double d, const ContactParams& p, double* magnitude);

/// One pair's separation, energy and the forces on its four nodes (columns),
/// exactly -dE/dx: for a vertex p and triangle (a, b, c) the columns are
/// p, a, b, c; for edges p0-p1 and q0-q1 they are p0, p1, q0, q1.
struct PairContact {
  double distance = 0.0;
  double energy = 0.0;
  Eigen::Matrix<double, 3, 4> force = Eigen::Matrix<double, 3, 4>::Zero();
};
PairContact vertex_triangle_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                    const ContactParams& params);
PairContact edge_edge_contact(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                              const ContactParams& params);

class ContactModel {
 public:
  ContactModel(const TetMesh& mesh, const ContactParams& params);

  const std::vector<SurfaceEdge>& edges() const { return edges_; }
  const ContactParams& params() const { return params_; }
  void set_params(const ContactParams& p);

  /// Add contact forces at positions x (xyz interleaved, whole mesh) into f;
  /// with tally non-null also sum energy and count contacts. Marks the
  /// surface nodes in contact (see in_contact()).
  void add_forces(const double* x, double* f, ContactTally* tally);

  /// Per surface node (index n - first_surface_node), 1 if it took part in a
  /// contact in the last evaluation.
  const std::vector<std::uint8_t>& in_contact() const { return in_contact_; }

  /// Number of candidate pairs, of near pairs (evaluated each step) and of
  /// grid rebuilds and near-list refreshes so far (for benchmarks).
  std::size_t candidate_pairs() const { return vt_.size() + ee_.size(); }
  std::size_t near_pairs() const { return near_.size(); }
  std::int64_t rebuilds() const { return rebuilds_; }
  std::int64_t near_refreshes() const { return near_refreshes_; }

  /// Force the next evaluation to rebuild its candidate lists.
  void invalidate() {
    built_ = false;
    near_built_ = false;
  }

 private:
  struct Pair {
    std::int32_t a, b;  ///< vertex/triangle or edge/edge indices
  };
  void rebuild(const double* x);
  void refresh_near(const double* x);
  /// Whether the surface has moved far enough from positions `at` that a
  /// pair's distance may have shrunk by more than `skin`.
  bool moved_past(const double* x, const std::vector<double>& at, double skin) const;
  /// Candidate i (vertex-triangle first, then edge-edge), skipping the
  /// closest points when its distance surely reaches `beyond`.
  PairContact evaluate(const double* x, std::int64_t i, double beyond) const;

  const TetMesh& mesh_;
  ContactParams params_;
  std::vector<SurfaceEdge> edges_;
  std::vector<Pair> vt_, ee_;
  std::vector<double> built_at_;  ///< surface positions at the last build
  // Candidates within range + near skin (indices into vt_ then ee_), in
  // candidate order, and the surface positions when they were picked.
  std::vector<std::int32_t> near_;
  std::vector<double> near_at_;
  bool near_built_ = false;
  std::int64_t near_refreshes_ = 0;
  bool built_ = false;
  std::int64_t rebuilds_ = 0;
  std::vector<std::uint8_t> in_contact_;
  // Per-pair results of the last evaluation, scattered in pair order.
  std::vector<PairContact> pair_;
};

}  // namespace sulci
