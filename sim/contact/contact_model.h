#pragma once
/// @file contact_model.h
/// Self-avoidance of the free surface (supplement, "Self-avoidance of the
/// surface"): vertex-triangle and edge-edge pairs closer than the contact
/// range d_c carry the energy K a^3 ((d_c - d)/d_c)^2 (the supplement's K a^2 in
/// its units, a = 1), an edge-edge pair's
/// times a weight that takes it smoothly to 0 at parallel edges
/// (parallel_weight() in sim/contact/contact_pair_batch.h). Candidate pairs (closer
/// than d_c + skin) come from uniform grids of the features' centres
/// (sim/contact/feature_centre_grid.h), made against reference positions of the surface
/// nodes. Once a node departs from its reference (less the mean
/// displacement) by more than half the skin, the nodes past a quarter of it
/// are reset, and only their features look for pairs again in grids made
/// anew (all of them once a quarter of the nodes have moved). Each step
/// evaluates only the candidates within range + near skin of a second
/// reference, kept up to date in the same way, in batches of vector lanes
/// (sim/contact/contact_pair_batch.h). Pairs are evaluated and their forces added in a fixed
/// order, so forces are the same bits with any thread count.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/contact/feature_centre_grid.h"
#include "sim/mesh/tet_mesh.h"

namespace sulci {

/// An edge of the surface triangulation (image bits as for triangles).
struct SurfaceEdge {
  std::array<std::int32_t, 2> node;
  std::uint8_t image;
};

/// Stiffness and range of the contact penalty.
struct ContactParams {
  double stiffness = 30.0;   ///< K a^3, the energy at zero separation
  double range = 1.0 / 3.0;  ///< d_c, absolute length
  double skin = 0.25;        ///< extra candidate distance, absolute length
  double near_skin = 0.08;   ///< extra distance of the pairs evaluated each step
};

/// What a contact evaluation reports.
struct ContactTally {
  double energy = 0.0;
  std::int64_t contacts = 0;  ///< pairs closer than the range
};

/// The penalty K a^3 ((d_c - d)/d_c)^2 for d < d_c, else 0. Sets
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

  /// A pair in range at the last evaluation: its kind, its corners' mesh
  /// nodes and their positions unwrapped by the pair's periods.
  struct PairInRange {
    bool vertex_triangle;
    std::int32_t node[4];
    Eigen::Vector3d corner[4];
  };
  /// The pairs within range at positions x, which must be those of the last
  /// add_forces() call, in the order their forces were added.
  void pairs_in_range(const double* x, std::vector<PairInRange>& out) const;
  /// The near pairs past the range but closer than `reach` at positions x
  /// (those of the last add_forces() call), in candidate order: the pairs a
  /// step may bring into range (the Newton minimizer anticipates them).
  void pairs_entering(const double* x, double reach, std::vector<PairInRange>& out) const;

  /// Per surface node (index n - first_surface_node), 1 if it took part in a
  /// contact in the last evaluation.
  const std::vector<std::uint8_t>& in_contact() const { return in_contact_; }

  /// Number of candidate pairs, of near pairs (evaluated each step), of
  /// whole grid rebuilds, of partial candidate updates and of near-list
  /// updates so far (for benchmarks and tests).
  std::size_t candidate_pairs() const { return vt_.size() + ee_.size(); }
  std::size_t near_pairs() const { return near_.size(); }
  std::int64_t rebuilds() const { return rebuilds_; }
  std::int64_t partial_updates() const { return partial_updates_; }
  std::int64_t near_refreshes() const { return near_refreshes_; }

  /// Force the next evaluation to rebuild its candidate lists.
  void invalidate() { built_ = false; }

 private:
  /// A candidate pair with what its evaluation needs: the surface-local
  /// nodes of its four corners (vertex p then triangle a, b, c; or edge p0,
  /// p1 then edge q0, q1) and the whole periods added to each corner's x
  /// and y (the features' image bits and the second feature's nearest
  /// image, fixed when the pair is found: features in range are far closer
  /// than half a box, so the image never changes while the pair is kept).
  struct Candidate {
    std::int32_t a, b;  ///< vertex/triangle or edge/edge ids: the lists' order
    std::int32_t node[4];
    std::int8_t period[4][2];
    /// Within range + near skin at near_at_ (evaluated each step).
    std::uint8_t near;
  };
  /// Surface nodes that moved from the reference `at` so far that a pair
  /// may have come closer by more than `skin`: marks them in moved_, resets
  /// their references and returns their number (0: the lists stay valid;
  /// all nodes when many or non-finite ones moved).
  std::size_t count_moved_nodes(const double* x, std::vector<double>& at, double skin);
  /// Drop the pairs of features with a moved node and find theirs anew at
  /// the grid reference (all pairs if `all`).
  void update_candidates(bool all);
  /// Make the records of the features with a moved node (all if `all`) at
  /// the grid reference, then the grids of all features.
  void place_features(bool all);
  /// How close a candidate is at the near reference to be a near pair.
  double near_reach() const { return params_.range + params_.near_skin; }
  /// Re-pick the near flags of candidates with a moved node (all if `all`;
  /// none unless `repick`), then list the near candidates.
  void update_near(bool repick, bool all);
  /// Candidate i: vertex-triangle ones first, then edge-edge.
  Candidate& candidate(std::int64_t i) {
    const std::int64_t nvt = std::int64_t(vt_.size());
    return i < nvt ? vt_[std::size_t(i)] : ee_[std::size_t(i - nvt)];
  }
  const Candidate& candidate(std::int64_t i) const {
    return const_cast<ContactModel*>(this)->candidate(i);
  }
  /// Whether candidate c has a node marked in moved_.
  bool touches(const Candidate& c) const;
  /// The candidate for vertex (mesh node) and triangle t, the vertex moved
  /// by (kx, ky) periods; or for edges e1 and e2, the second one moved so.
  Candidate vertex_triangle_candidate(std::int32_t vertex, std::int32_t t, int kx, int ky) const;
  Candidate edge_edge_candidate(std::int32_t e1, std::int32_t e2, int kx, int ky) const;
  /// Distances of the pairs of one kind in `list` at `surface`: f(j, d).
  template <class F>
  void distances(const double* surface, const std::vector<Candidate>& list, bool vertex_triangle,
                 F&& f) const;
  /// Evaluate pairs j = 0 .. n-1 at surface positions `surface` in batches
  /// of one kind: get(j) gives the candidate, is_vt(j) its kind; with
  /// `penalty` also energies and forces. sink(j, result, lane) takes each.
  template <class Get, class IsVt, class Sink>
  void evaluate(const double* surface, std::int64_t n, Get&& get, IsVt&& is_vt, bool penalty,
                Sink&& sink) const;

  const TetMesh& mesh_;
  ContactParams params_;
  std::vector<SurfaceEdge> edges_;
  std::vector<Candidate> vt_, ee_;
  std::vector<double> built_at_;  ///< the candidates' reference surface positions
  std::vector<double> near_at_;   ///< the near flags' reference surface positions
  /// The candidates with their near flag set, in candidate order
  /// (vertex-triangle first, then edge-edge).
  std::vector<std::int32_t> near_;
  std::vector<std::uint8_t> moved_;  ///< per surface node, from count_moved_nodes()
  std::vector<double> departure_;    ///< scratch of count_moved_nodes()
  /// A feature at built_at_ as the grids see it: box, ball and nodes (mesh
  /// ids), in single precision (the tests take a margin: they only drop
  /// pairs that are surely too far).
  using Bounds = FeatureCentreGrid::Feature;
  // Triangles, edges and surface vertices by their centres at built_at_;
  // which features have a moved node.
  FeatureCentreGrid tri_grid_, edge_grid_, vertex_grid_;
  /// Grid rows, in candidate cutoffs: measured fastest here between 2.5 and
  /// 5 (fewer rows per query against more features in each).
  static constexpr double kCellWidth = 3.5;
  std::vector<Bounds> tri_bounds_, edge_bounds_, vertex_bounds_;
  std::vector<std::uint8_t> tri_hit_, edge_hit_;
  bool built_ = false;
  std::int64_t rebuilds_ = 0, partial_updates_ = 0, near_refreshes_ = 0;
  std::vector<std::uint8_t> in_contact_;
  // Per thread, the near pairs found in range in the last evaluation.
  struct Hit {
    Hit() {}               // left unset: every field is written when a pair is found in range
    std::int32_t node[4];  ///< the candidate's surface nodes
    std::int32_t index;    ///< the candidate's
    double energy;
    double force[4][3];
  };
  std::vector<std::vector<Hit>> hits_;
  /// Per thread, what the list updates reuse from one update to the next.
  struct Scratch {
    std::vector<Candidate> vt, ee;                     ///< pairs found by this thread
    std::vector<FeatureCentreGrid::NearFeature> near;  ///< features met by one grid query
    std::vector<std::int32_t> picked;  ///< candidates to re-pick, then the near ones
  };
  std::vector<Scratch> scratch_;
  std::vector<Candidate> found_vt_, found_ee_;  ///< new pairs of an update, all threads
};

}  // namespace sulci
