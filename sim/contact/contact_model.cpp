#include "sim/contact/contact_model.h"

#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>

#include "sim/contact/contact_pair_batch.h"
#include "sim/contact/surface_geometry.h"

namespace sulci {

namespace {

using Vec3 = Eigen::Vector3d;

// Surface node positions, node n at p[3 (n - first)]: the current state (the
// surface part of x) or the positions a list was made against.
struct Positions {
  const double* p;
  std::int32_t first;
  Vec3 operator()(std::int32_t n) const {
    return Eigen::Map<const Vec3>(p + 3 * std::size_t(n - first));
  }
};

// Vertex v of a feature, unwrapped by its image bits.
Vec3 feature_vertex(const TetMesh& m, const Positions& x, std::int32_t node, std::uint8_t image,
                    int v) {
  return x(node) + image_offset(m, image, v);
}

// One pair through the batch kernels, as a PairContact.
PairContact one_pair(bool vertex_triangle, const Vec3 (&v)[4], const ContactParams& params) {
  PairBatchResult r;
  const PenaltyParams penalty{params.stiffness, params.range};
  evaluate_one_pair(vertex_triangle, v, &penalty, r);
  PairContact c;
  c.distance = r.distance[0];
  c.energy = r.energy[0];
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) c.force(d, k) = r.force[k][d][0];
  return c;
}

}  // namespace

double contact_penalty(double d, const ContactParams& p, double* magnitude) {
  return penalty_at(d, {p.stiffness, p.range}, magnitude);
}

PairContact vertex_triangle_contact(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                    const ContactParams& params) {
  return one_pair(true, {p, a, b, c}, params);
}

PairContact edge_edge_contact(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                              const ContactParams& params) {
  return one_pair(false, {p0, p1, q0, q1}, params);
}

ContactModel::ContactModel(const TetMesh& mesh, const ContactParams& params)
    : mesh_(mesh), params_(params) {
  // Unique edges of the surface triangles, in order of their node pair.
  std::map<std::pair<std::int32_t, std::int32_t>, SurfaceEdge> unique;
  for (const SurfaceTriangle& t : mesh.surface)
    for (int k = 0; k < 3; ++k) {
      const int i = k, j = (k + 1) % 3;
      SurfaceEdge e{{t.node[i], t.node[j]},
                    std::uint8_t(((t.image >> (2 * i)) & 3) | (((t.image >> (2 * j)) & 3) << 2))};
      if (e.node[0] > e.node[1]) {
        std::swap(e.node[0], e.node[1]);
        e.image = std::uint8_t(((e.image & 3) << 2) | ((e.image >> 2) & 3));
      }
      unique.emplace(std::pair{e.node[0], e.node[1]}, e);
    }
  for (const auto& [key, e] : unique) edges_.push_back(e);
  in_contact_.assign(std::size_t(mesh.nx) * mesh.ny, 0);
}

void ContactModel::set_params(const ContactParams& p) {
  // A new stiffness changes no list: only new distances rebuild them.
  const bool same_lists =
      p.range == params_.range && p.skin == params_.skin && p.near_skin == params_.near_skin;
  params_ = p;
  if (!same_lists) built_ = false;
}

std::size_t ContactModel::count_moved_nodes(const double* x, std::vector<double>& at, double skin) {
  // The two features of a pair share no node, and a motion common to all
  // nodes changes no distance: measured from the mean displacement u, a
  // pair's distance has shrunk by at most the sum of the two largest
  // |u_i - u| since the positions `at` (which may mix nodes reset at
  // different times: the bound holds for any common u).
  const std::size_t s0 = 3 * std::size_t(mesh_.first_surface_node());
  const std::size_t n = at.size() / 3;
  const double* xs = x + s0;
  double mean[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3 * n; i += 3)
    for (int d = 0; d < 3; ++d) mean[d] += xs[i + d] - at[i + d];
  for (double& m : mean) m /= double(std::max<std::size_t>(n, 1));
  departure_.resize(n);
  double first = 0.0;  // the largest squared departure
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double u = xs[3 * i + d] - at[3 * i + d] - mean[d];
      d2 += u * u;
    }
    departure_[i] = d2;
    if (!(d2 <= first)) {
      finite = finite && std::isfinite(d2);
      first = d2;
    }
  }
  moved_.assign(n, 0);
  // While every node stays within half the skin, any two sum to at most the
  // skin. Once one has gone past, the nodes past a quarter of it are reset
  // (so that resets come in batches: measured here, fewer and larger
  // batches than from a third), all of them once many have moved.
  if (finite && !(first > 0.25 * skin * skin)) return 0;
  const double reset2 = skin * skin / 16.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += !(departure_[i] <= reset2);
  if (!finite || count > n / 4) {
    at.assign(xs, xs + 3 * n);
    moved_.assign(n, 1);
    return n;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!(departure_[i] <= reset2)) {
      moved_[i] = 1;
      for (int d = 0; d < 3; ++d) at[3 * i + d] = xs[3 * i + d] - mean[d];
    }
  return count;
}

ContactModel::Candidate ContactModel::vertex_triangle_candidate(std::int32_t vertex, std::int32_t t,
                                                                int kx, int ky) const {
  const std::int32_t first = mesh_.first_surface_node();
  const SurfaceTriangle& tri = mesh_.surface[std::size_t(t)];
  Candidate q{vertex, t, {vertex - first}, {{std::int8_t(kx), std::int8_t(ky)}}, 0};
  for (int k = 0; k < 3; ++k) {
    q.node[k + 1] = tri.node[k] - first;
    q.period[k + 1][0] = std::int8_t((tri.image >> (2 * k)) & 1);
    q.period[k + 1][1] = std::int8_t((tri.image >> (2 * k + 1)) & 1);
  }
  return q;
}

ContactModel::Candidate ContactModel::edge_edge_candidate(std::int32_t e1, std::int32_t e2, int kx,
                                                          int ky) const {
  const std::int32_t first = mesh_.first_surface_node();
  const SurfaceEdge &a = edges_[std::size_t(e1)], &b = edges_[std::size_t(e2)];
  Candidate q{e1, e2, {}, {}, 0};
  for (int k = 0; k < 2; ++k) {
    q.node[k] = a.node[k] - first;
    q.period[k][0] = std::int8_t((a.image >> (2 * k)) & 1);
    q.period[k][1] = std::int8_t((a.image >> (2 * k + 1)) & 1);
    q.node[k + 2] = b.node[k] - first;
    q.period[k + 2][0] = std::int8_t(((b.image >> (2 * k)) & 1) + kx);
    q.period[k + 2][1] = std::int8_t(((b.image >> (2 * k + 1)) & 1) + ky);
  }
  return q;
}

template <class Get, class IsVt, class Sink>
void ContactModel::evaluate(const double* surface, std::int64_t n, Get&& get, IsVt&& is_vt,
                            bool penalty, Sink&& sink) const {
  const double box[2] = {mesh_.box_x, mesh_.box_y};
  const PenaltyParams params{params_.stiffness, params_.range};
  PairBatch in;
  PairBatchResult out;
  for (std::int64_t j = 0; j < n;) {
    // Corners of up to kPairBatch pairs of one kind, unwrapped by their periods.
    const bool vt = is_vt(j);
    const std::int64_t start = j;
    int lanes = 0;
    for (; j < n && lanes < kPairBatch && is_vt(j) == vt; ++j, ++lanes) {
      const Candidate& q = get(j);
      // Most pairs lie off the seam: no periods to add.
      std::uint64_t wraps;
      static_assert(sizeof q.period == sizeof wraps);
      std::memcpy(&wraps, q.period, sizeof wraps);
      for (int k = 0; k < 4; ++k) {
        const double* p = surface + 3 * std::size_t(q.node[k]);
        for (int d = 0; d < 3; ++d) in.corner[k][d][lanes] = p[d];
      }
      if (wraps)
        for (int k = 0; k < 4; ++k)
          for (int d = 0; d < 2; ++d) in.corner[k][d][lanes] += q.period[k][d] * box[d];
    }
    (vt ? vertex_triangle_batch : edge_edge_batch)(in, lanes, penalty ? &params : nullptr, out);
    for (int l = 0; l < lanes; ++l) sink(start + l, out, l);
  }
}

template <class F>
void ContactModel::distances(const double* surface, const std::vector<Candidate>& list,
                             bool vertex_triangle, F&& f) const {
  evaluate(
      surface, std::int64_t(list.size()),
      [&](std::int64_t j) -> const Candidate& { return list[std::size_t(j)]; },
      [&](std::int64_t) { return vertex_triangle; }, false,
      [&](std::int64_t j, const PairBatchResult& r, int lane) {
        f(std::size_t(j), r.distance[lane]);
      });
}

bool ContactModel::touches(const Candidate& c) const {
  return moved_[std::size_t(c.node[0])] | moved_[std::size_t(c.node[1])] |
         moved_[std::size_t(c.node[2])] | moved_[std::size_t(c.node[3])];
}

void ContactModel::update_near(bool repick, bool all) {
  // Candidates with a node that moved are picked again (within range + near
  // skin at the near reference); until the nodes move past the near skin no
  // other candidate can come within range. Each thread takes one run of the
  // candidates, evaluates its touched ones in batches and lists its near
  // ones: the runs in thread order are the near list, in candidate order.
  const double reach = near_reach();
  const std::int64_t nvt = std::int64_t(vt_.size()), total = nvt + std::int64_t(ee_.size());
  int team = 1;
#pragma omp parallel
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single nowait
    team = int(nt);
    const std::int64_t from = total * t / nt, to = total * (t + 1) / nt;
    std::vector<std::int32_t>& picked = scratch_[std::size_t(t)].picked;
    picked.clear();
    if (repick) {
      for (std::int64_t i = from; i < to; ++i)
        if (all || touches(candidate(i))) picked.push_back(std::int32_t(i));
      evaluate(
          near_at_.data(), std::int64_t(picked.size()),
          [&](std::int64_t j) -> const Candidate& { return candidate(picked[std::size_t(j)]); },
          [&](std::int64_t j) { return picked[std::size_t(j)] < nvt; }, false,
          [&](std::int64_t j, const PairBatchResult& r, int l) {
            candidate(picked[std::size_t(j)]).near = r.distance[l] < reach;
          });
      picked.clear();
    }
    for (std::int64_t i = from; i < to; ++i)
      if (candidate(i).near) picked.push_back(std::int32_t(i));
  }
  near_.clear();
  for (int t = 0; t < team; ++t)
    near_.insert(near_.end(), scratch_[std::size_t(t)].picked.begin(),
                 scratch_[std::size_t(t)].picked.end());
  if (repick) ++near_refreshes_;
}

namespace {

// The grid record of a feature with `count` vertices v (unwrapped) and nodes.
template <int count>
FeatureCentreGrid::Feature feature_bounds(const Vec3 (&v)[count], const std::int32_t* nodes) {
  Vec3 lo = v[0], hi = v[0], c = v[0];
  for (int k = 1; k < count; ++k) {
    lo = lo.cwiseMin(v[k]);
    hi = hi.cwiseMax(v[k]);
    c += v[k];
  }
  c /= double(count);
  double r2 = 0.0;
  for (int k = 0; k < count; ++k) r2 = std::max(r2, (v[k] - c).squaredNorm());
  FeatureCentreGrid::Feature b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = float(lo[d]);
    b.hi[d] = float(hi[d]);
    b.center[d] = float(c[d]);
  }
  b.radius = float(std::sqrt(r2));
  for (int k = 0; k < 3; ++k) b.node[k] = k < count ? nodes[k] : -1;
  return b;
}

}  // namespace

void ContactModel::place_features(bool all) {
  const TetMesh& m = mesh_;
  const Positions r{built_at_.data(), m.first_surface_node()};
  auto triangle_record = [&](std::size_t t) {
    const SurfaceTriangle& tri = m.surface[t];
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) v[k] = feature_vertex(m, r, tri.node[k], tri.image, k);
    return feature_bounds(v, tri.node.data());
  };
  auto edge_record = [&](std::size_t e) {
    const SurfaceEdge& edge = edges_[e];
    Vec3 v[2];
    for (int k = 0; k < 2; ++k) v[k] = feature_vertex(m, r, edge.node[k], edge.image, k);
    return feature_bounds(v, edge.node.data());
  };
  auto vertex_record = [&](std::size_t s) {
    const std::int32_t node = m.first_surface_node() + std::int32_t(s);
    const Vec3 v[1] = {r(node)};
    return feature_bounds(v, &node);
  };
  const std::size_t ns = moved_.size();
  if (all) {
    tri_bounds_.resize(m.surface.size());
    edge_bounds_.resize(edges_.size());
    vertex_bounds_.resize(ns);
  }
  // The moved features' records anew (all of them on a rebuild), then the
  // three grids of their centres made again, side by side.
  const double cell = kCellWidth * (params_.range + params_.skin);
  auto place = [&](FeatureCentreGrid& grid, const std::vector<std::uint8_t>& hit,
                   std::vector<Bounds>& bounds, auto&& record) {
    for (std::size_t i = 0; i < hit.size(); ++i)
      if (all || hit[i]) bounds[i] = record(i);
    grid.build(m.box_x, m.box_y, cell, bounds);
  };
#pragma omp parallel sections
  {
#pragma omp section
    place(tri_grid_, tri_hit_, tri_bounds_, triangle_record);
#pragma omp section
    place(edge_grid_, edge_hit_, edge_bounds_, edge_record);
#pragma omp section
    place(vertex_grid_, moved_, vertex_bounds_, vertex_record);
  }
}

void ContactModel::update_candidates(bool all) {
  const TetMesh& m = mesh_;
  const double cutoff = params_.range + params_.skin;
  const std::int32_t first = m.first_surface_node();
  const std::size_t ns = std::size_t(m.nx) * m.ny;
  // The features with a moved node lose their pairs and look for new ones.
  tri_hit_.assign(m.surface.size(), 1);
  edge_hit_.assign(edges_.size(), 1);
  if (!all) {
    for (std::size_t t = 0; t < m.surface.size(); ++t) {
      const auto& n = m.surface[t].node;
      tri_hit_[t] = moved_[n[0] - first] | moved_[n[1] - first] | moved_[n[2] - first];
    }
    for (std::size_t e = 0; e < edges_.size(); ++e)
      edge_hit_[e] = moved_[edges_[e].node[0] - first] | moved_[edges_[e].node[1] - first];
  }
  if (all) {
    vt_.clear();
    ee_.clear();
    ++rebuilds_;
    // Non-finite positions get no candidates; the simulation's fault check
    // rolls such a state back.
    for (double c : built_at_)
      if (!std::isfinite(c)) {
        built_ = false;
        return;
      }
  } else {
    ++partial_updates_;
    // Kept pairs (no node moved) move down in place.
    auto keep = [&](std::vector<Candidate>& list) {
      std::size_t k = 0;
      for (const Candidate& q : list)
        if (!touches(q)) list[k++] = q;
      list.resize(k);
    };
#pragma omp parallel sections
    {
#pragma omp section
      keep(vt_);
#pragma omp section
      keep(ee_);
    }
  }
  place_features(all);

  // New candidates within the cutoff that share no node. Threads gather
  // the pairs that the grids pass into their own lists and keep those
  // within the cutoff; sorting makes the result independent of the threads.
  auto before = [](const Candidate& p, const Candidate& q) {
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  };
  int team = 1;
  // The single-precision tests widen the cutoff by more than their rounding.
  double largest = 1.0;
  for (const double c : built_at_) largest = std::max(largest, std::abs(c));
  const float wide = float(cutoff + 64.0 * double(FLT_EPSILON) * largest);
#pragma omp parallel
  {
    Scratch& mine = scratch_[std::size_t(omp_get_thread_num())];
    std::vector<Candidate>&vt = mine.vt, &ee = mine.ee;
    vt.clear();
    ee.clear();
    // The grids pass the features that share no node with the query and
    // come within the cutoff of it by ball and box (lower bounds on their
    // distance that need no closest point), with the periods that bring
    // each nearest: candidates.
    std::vector<FeatureCentreGrid::NearFeature>& near = mine.near;
    auto gather = [&](const FeatureCentreGrid& grid, const Bounds& b) {
      near.clear();
      grid.near(b, wide, near);
    };
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t s = 0; s < std::int64_t(ns); ++s) {
      if (!moved_[std::size_t(s)]) continue;
      // The triangles met are moved to the vertex: the vertex by the opposite.
      gather(tri_grid_, vertex_bounds_[std::size_t(s)]);
      for (const FeatureCentreGrid::NearFeature& t : near)
        vt.push_back(vertex_triangle_candidate(first + std::int32_t(s), t.id, -t.kx, -t.ky));
    }
    // Unmoved vertices near moved triangles (none when all moved).
    if (!all) {
#pragma omp for schedule(dynamic, 16) nowait
      for (std::int64_t t = 0; t < std::int64_t(m.surface.size()); ++t) {
        if (!tri_hit_[std::size_t(t)]) continue;
        gather(vertex_grid_, tri_bounds_[std::size_t(t)]);
        for (const FeatureCentreGrid::NearFeature& v : near)
          if (!moved_[std::size_t(v.id)])
            vt.push_back(vertex_triangle_candidate(first + v.id, std::int32_t(t), v.kx, v.ky));
      }
    }
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t e = 0; e < std::int64_t(edges_.size()); ++e) {
      if (!edge_hit_[std::size_t(e)]) continue;
      gather(edge_grid_, edge_bounds_[std::size_t(e)]);
      const std::int32_t e1 = std::int32_t(e);
      for (const FeatureCentreGrid::NearFeature& o : near) {
        // A pair of two moved edges is taken from the first of them; the
        // second edge of a pair is the one moved by the periods.
        if (edge_hit_[std::size_t(o.id)] && o.id <= e1) continue;
        ee.push_back(o.id > e1 ? edge_edge_candidate(e1, o.id, o.kx, o.ky)
                               : edge_edge_candidate(o.id, e1, -o.kx, -o.ky));
      }
    }
    // Only the pairs within the cutoff at the grid reference stay (the near
    // flag holds that until it is set at the near reference), sorted.
    for (std::vector<Candidate>* list : {&vt, &ee}) {
      const bool is_vt = list == &vt;
      std::vector<Candidate>& l = *list;
      distances(built_at_.data(), l, is_vt,
                [&](std::size_t j, double d) { l[j].near = d < cutoff; });
      std::size_t k = 0;
      for (std::size_t j = 0; j < l.size(); ++j)
        if (l[j].near) l[k++] = l[j];
      l.resize(k);
      distances(near_at_.data(), l, is_vt,
                [&](std::size_t j, double d) { l[j].near = d < near_reach(); });
      std::sort(l.begin(), l.end(), before);
    }
#pragma omp single
    team = omp_get_num_threads();
  }
  // Each thread's sorted runs, merged (a pair is found by one query only,
  // so there are no repeats), then merged with the kept pairs (none of
  // which has a moved feature, so the two lists are disjoint); the two kinds
  // side by side.
  auto add_new = [&](std::vector<Candidate>& kept, std::vector<Candidate>& found,
                     std::vector<Candidate> Scratch::*part) {
    found.clear();
    for (int t = 0; t < team; ++t) {
      const std::vector<Candidate>& run = scratch_[std::size_t(t)].*part;
      const std::ptrdiff_t middle = std::ptrdiff_t(found.size());
      found.insert(found.end(), run.begin(), run.end());
      std::inplace_merge(found.begin(), found.begin() + middle, found.end(), before);
    }
    // Merged from the back, in place.
    std::size_t i = kept.size(), j = found.size();
    kept.resize(i + j);
    for (std::size_t out = kept.size(); j > 0;) {
      if (i > 0 && before(found[j - 1], kept[i - 1]))
        kept[--out] = kept[--i];
      else
        kept[--out] = found[--j];
    }
  };
#pragma omp parallel sections
  {
#pragma omp section
    add_new(vt_, found_vt_, &Scratch::vt);
#pragma omp section
    add_new(ee_, found_ee_, &Scratch::ee);
  }
}

void ContactModel::add_forces(const double* x, double* f, ContactTally* tally) {
  // Bring the candidate list and then the near list up to date with the
  // nodes that moved since their references were taken.
  const std::size_t s0 = 3 * std::size_t(mesh_.first_surface_node());
  const std::size_t ns = std::size_t(mesh_.nx) * mesh_.ny;
  scratch_.resize(std::size_t(omp_get_max_threads()));
  if (!built_) {
    built_ = true;
    built_at_.assign(x + s0, x + s0 + 3 * ns);
    near_at_ = built_at_;
    moved_.assign(ns, 1);
    update_candidates(true);
    update_near(true, true);
  } else {
    const std::size_t moved = count_moved_nodes(x, built_at_, params_.skin);
    if (moved) update_candidates(moved == ns);
    // The near list follows new candidates even where no node passed the
    // near skin (then nothing is re-picked).
    const std::size_t near_moved = count_moved_nodes(x, near_at_, params_.near_skin);
    if (moved || near_moved) update_near(near_moved > 0, near_moved == ns);
  }
  const std::int64_t nvt = std::int64_t(vt_.size()), total = std::int64_t(near_.size());

  // Each thread evaluates one contiguous run of the near pairs in batches
  // and keeps those in range, so the runs taken in thread order are in pair
  // order... (Every list is cleared first: the team may be smaller than the
  // maximum.)
  hits_.resize(std::size_t(omp_get_max_threads()));
  for (std::vector<Hit>& run : hits_) run.clear();
  const double* surface = x + s0;
#pragma omp parallel
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::int64_t from = total * t / nt, to = total * (t + 1) / nt;
    std::vector<Hit>& mine = hits_[std::size_t(t)];
    auto index = [&](std::int64_t j) { return std::int64_t(near_[std::size_t(from + j)]); };
    evaluate(
        surface, to - from, [&](std::int64_t j) -> const Candidate& { return candidate(index(j)); },
        [&](std::int64_t j) { return index(j) < nvt; }, true,
        [&](std::int64_t j, const PairBatchResult& r, int l) {
          if (!(r.distance[l] < params_.range)) return;
          Hit& h = mine.emplace_back();
          const Candidate& q = candidate(index(j));
          for (int k = 0; k < 4; ++k) h.node[k] = q.node[k];
          h.index = std::int32_t(index(j));
          h.energy = r.energy[l];
          for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d) h.force[k][d] = r.force[k][d][l];
        });
  }
  // ...and are added to the nodes in that order, the same whatever the
  // thread count: each thread walks all hits and adds to its own range of
  // surface nodes.
  const std::int64_t ns64 = std::int64_t(ns);
#pragma omp parallel
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::int32_t lo = std::int32_t(ns64 * t / nt), hi = std::int32_t(ns64 * (t + 1) / nt);
    std::fill(in_contact_.begin() + lo, in_contact_.begin() + hi, 0);
    for (const std::vector<Hit>& run : hits_)
      for (const Hit& h : run) {
        for (int k = 0; k < 4; ++k) {
          const std::int32_t n = h.node[k];
          if (n < lo || n >= hi) continue;
          double* fn = f + s0 + 3 * std::size_t(n);
          for (int d = 0; d < 3; ++d) fn[d] += h.force[k][d];
          in_contact_[std::size_t(n)] = 1;
        }
      }
  }
  if (tally) {
    tally->energy = 0.0;
    tally->contacts = 0;
    for (const std::vector<Hit>& run : hits_)
      for (const Hit& h : run) {
        tally->energy += h.energy;
        ++tally->contacts;
      }
  }
}

void ContactModel::pairs_in_range(const double* x, std::vector<PairInRange>& out) const {
  out.clear();
  const std::int32_t first = mesh_.first_surface_node();
  const std::int64_t nvt = std::int64_t(vt_.size());
  for (const std::vector<Hit>& run : hits_)
    for (const Hit& h : run) {
      const Candidate& q = candidate(h.index);
      PairInRange& p = out.emplace_back();
      p.vertex_triangle = h.index < nvt;
      for (int k = 0; k < 4; ++k) {
        p.node[k] = first + q.node[k];
        p.corner[k] = Eigen::Map<const Vec3>(x + 3 * std::size_t(p.node[k])) +
                      Vec3(q.period[k][0] * mesh_.box_x, q.period[k][1] * mesh_.box_y, 0.0);
      }
    }
}

void ContactModel::pairs_entering(const double* x, double reach,
                                  std::vector<PairInRange>& out) const {
  out.clear();
  const std::int32_t first = mesh_.first_surface_node();
  const std::int64_t nvt = std::int64_t(vt_.size());
  for (const std::int32_t i : near_) {
    const Candidate& q = candidate(i);
    PairInRange p;
    p.vertex_triangle = i < nvt;
    for (int k = 0; k < 4; ++k) {
      p.node[k] = first + q.node[k];
      p.corner[k] = Eigen::Map<const Vec3>(x + 3 * std::size_t(p.node[k])) +
                    Vec3(q.period[k][0] * mesh_.box_x, q.period[k][1] * mesh_.box_y, 0.0);
    }
    PairBatchResult r;
    evaluate_one_pair(p.vertex_triangle, p.corner, nullptr, r);
    if (r.distance[0] >= params_.range && r.distance[0] < reach) out.push_back(p);
  }
}

}  // namespace sulci
