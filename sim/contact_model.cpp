#include "sim/contact_model.h"

#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "sim/periodic.h"
#include "sim/surface_geometry.h"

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

// Shift p by whole periods so that it lies nearest to `ref` laterally. Pairs
// are matched by feature centroids: features in range are far closer than
// half a box, so the choice of image never flips between neighbouring states.
Vec3 nearest_image(const TetMesh& m, Vec3 p, const Vec3& ref) {
  p.x() -= m.box_x * nearest_periods(p.x() - ref.x(), m.box_x);
  p.y() -= m.box_y * nearest_periods(p.y() - ref.y(), m.box_y);
  return p;
}

struct TriangleGeom {
  Vec3 v[3];
};
struct EdgeGeom {
  Vec3 v[2];
};

TriangleGeom triangle_geometry(const TetMesh& m, const Positions& x, const SurfaceTriangle& t) {
  TriangleGeom g;
  for (int k = 0; k < 3; ++k) g.v[k] = feature_vertex(m, x, t.node[k], t.image, k);
  return g;
}

EdgeGeom edge_geometry(const TetMesh& m, const Positions& x, const SurfaceEdge& e) {
  return {
      {feature_vertex(m, x, e.node[0], e.image, 0), feature_vertex(m, x, e.node[1], e.image, 1)}};
}

// A pair's unwrapped corners (the second feature moved to its image nearest
// the first) and a lower bound on their distance that needs no closest
// point: the rebuild keeps pairs by it, each step skips pairs by it.
struct PairGeom {
  Vec3 v[4];
  double lower;
};

// Vertex p and triangle (a, b, c): |p - centroid| less the centroid's
// distance to its farthest corner.
PairGeom vertex_triangle_geometry(const TetMesh& m, const Positions& x, std::int32_t vertex,
                                  const SurfaceTriangle& t) {
  const TriangleGeom g = triangle_geometry(m, x, t);
  const Vec3 c = (g.v[0] + g.v[1] + g.v[2]) / 3.0;
  const Vec3 p = nearest_image(m, x(vertex), c);
  const double r2 = std::max(
      {(g.v[0] - c).squaredNorm(), (g.v[1] - c).squaredNorm(), (g.v[2] - c).squaredNorm()});
  return {{p, g.v[0], g.v[1], g.v[2]}, (p - c).norm() - std::sqrt(r2)};
}

// Edges p0-p1 and q0-q1: their midpoints' distance less both half-lengths.
PairGeom edge_edge_geometry(const TetMesh& m, const Positions& x, const SurfaceEdge& e1,
                            const SurfaceEdge& e2) {
  const EdgeGeom a = edge_geometry(m, x, e1);
  const EdgeGeom b = edge_geometry(m, x, e2);
  const Vec3 ca = 0.5 * (a.v[0] + a.v[1]), cb = 0.5 * (b.v[0] + b.v[1]);
  const Vec3 shift = nearest_image(m, cb, ca) - cb;
  const double half = 0.5 * ((a.v[1] - a.v[0]).norm() + (b.v[1] - b.v[0]).norm());
  return {{a.v[0], a.v[1], b.v[0] + shift, b.v[1] + shift}, (cb + shift - ca).norm() - half};
}

PairContact far_apart() {
  PairContact r;
  r.distance = std::numeric_limits<double>::infinity();
  return r;
}

// Forces from separation vector diff (first feature minus second) with the
// weights that spread it over the four nodes (+ for the first feature).
PairContact pair_result(const Vec3& diff, const double w[4], const ContactParams& params) {
  PairContact r;
  r.distance = diff.norm();
  double magnitude;
  r.energy = contact_penalty(r.distance, params, &magnitude);
  if (magnitude > 0.0 && r.distance > 0.0) {
    const Vec3 n = diff / r.distance;
    for (int k = 0; k < 4; ++k) r.force.col(k) = magnitude * w[k] * n;
  }
  return r;
}

}  // namespace

double contact_penalty(double d, const ContactParams& p, double* magnitude) {
  if (d >= p.range) {
    *magnitude = 0.0;
    return 0.0;
  }
  const double g = (p.range - d) / p.range;
  *magnitude = 2.0 * p.stiffness * g / p.range;
  return p.stiffness * g * g;
}

PairContact vertex_triangle_contact(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                    const ContactParams& params) {
  // By the envelope theorem the closest point's weights carry the gradient.
  const Vec3 w = closest_point_on_triangle(p, a, b, c);
  const double weights[4] = {1.0, -w[0], -w[1], -w[2]};
  return pair_result(p - (w[0] * a + w[1] * b + w[2] * c), weights, params);
}

PairContact edge_edge_contact(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                              const ContactParams& params) {
  const Eigen::Vector2d st = closest_points_of_segments(p0, p1, q0, q1);
  const double s = st[0], t = st[1];
  const double weights[4] = {1.0 - s, s, -(1.0 - t), -t};
  return pair_result((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0)), weights, params);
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
  params_ = p;
  built_ = false;
}

std::size_t ContactModel::departed(const double* x, std::vector<double>& at, double skin) {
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
  // skin. Once one has gone past, the nodes past a third of it are reset
  // (so that resets come in batches), all of them once many have moved.
  if (finite && !(first > 0.25 * skin * skin)) return 0;
  const double reset2 = skin * skin / 9.0;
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

PairContact ContactModel::pair_at(const double* surface, bool vertex_triangle, Pair q,
                                  double beyond) const {
  const Positions x{surface, mesh_.first_surface_node()};
  if (vertex_triangle) {
    const PairGeom g = vertex_triangle_geometry(mesh_, x, q.a, mesh_.surface[std::size_t(q.b)]);
    return g.lower < beyond ? vertex_triangle_contact(g.v[0], g.v[1], g.v[2], g.v[3], params_)
                            : far_apart();
  }
  const PairGeom g =
      edge_edge_geometry(mesh_, x, edges_[std::size_t(q.a)], edges_[std::size_t(q.b)]);
  return g.lower < beyond ? edge_edge_contact(g.v[0], g.v[1], g.v[2], g.v[3], params_)
                          : far_apart();
}

PairContact ContactModel::evaluate_pair(const double* surface, std::int64_t i,
                                        double beyond) const {
  const std::int64_t nvt = std::int64_t(vt_.size());
  return i < nvt ? pair_at(surface, true, vt_[std::size_t(i)], beyond)
                 : pair_at(surface, false, ee_[std::size_t(i - nvt)], beyond);
}

bool ContactModel::touches(std::int64_t i, const std::vector<std::uint8_t>& moved) const {
  const std::int32_t s0 = mesh_.first_surface_node();
  const std::int64_t nvt = std::int64_t(vt_.size());
  if (i < nvt) {
    const Pair& q = vt_[std::size_t(i)];
    const SurfaceTriangle& t = mesh_.surface[std::size_t(q.b)];
    return moved[q.a - s0] | moved[t.node[0] - s0] | moved[t.node[1] - s0] | moved[t.node[2] - s0];
  }
  const Pair& q = ee_[std::size_t(i - nvt)];
  const SurfaceEdge &e1 = edges_[std::size_t(q.a)], &e2 = edges_[std::size_t(q.b)];
  return moved[e1.node[0] - s0] | moved[e1.node[1] - s0] | moved[e2.node[0] - s0] |
         moved[e2.node[1] - s0];
}

void ContactModel::update_near(bool all) {
  // Candidates with a node that moved are picked again (within range + near
  // skin at the near reference); until the nodes move past the near skin no
  // other candidate can come within range.
  const double reach = params_.range + params_.near_skin;
  const std::int64_t total = std::int64_t(vt_.size() + ee_.size());
  std::vector<std::uint8_t>& flag = near_flag_;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < total; ++i)
    if (all || touches(i, moved_))
      flag[std::size_t(i)] = evaluate_pair(near_at_.data(), i, reach).distance < reach;
  ++near_refreshes_;
}

void ContactModel::place_features(bool all) {
  const TetMesh& m = mesh_;
  const Positions r{built_at_.data(), m.first_surface_node()};
  auto triangle_box = [&](std::size_t t) {
    const TriangleGeom g = triangle_geometry(m, r, m.surface[t]);
    tri_lo_[t] = g.v[0].cwiseMin(g.v[1]).cwiseMin(g.v[2]);
    tri_hi_[t] = g.v[0].cwiseMax(g.v[1]).cwiseMax(g.v[2]);
  };
  auto edge_box = [&](std::size_t e) {
    const EdgeGeom g = edge_geometry(m, r, edges_[e]);
    edge_lo_[e] = g.v[0].cwiseMin(g.v[1]);
    edge_hi_[e] = g.v[0].cwiseMax(g.v[1]);
  };
  const std::size_t ns = moved_.size();
  if (all) {
    // A grid over the surface's z range with room for it to move.
    const double cutoff = params_.range + params_.skin;
    double zmin = 1e300, zmax = -1e300;
    for (std::size_t i = 0; i < ns; ++i) {
      zmin = std::min(zmin, built_at_[3 * i + 2]);
      zmax = std::max(zmax, built_at_[3 * i + 2]);
    }
    // Cells of 2.5 cutoffs: measured fastest here (fewer cells per feature
    // and per query, against more features per cell).
    for (FeatureGrid* g : {&tri_grid_, &edge_grid_, &vertex_grid_})
      g->reset(m.box_x, m.box_y, zmin - 4 * cutoff, zmax + 4 * cutoff, 2.5 * cutoff);
    tri_lo_.resize(m.surface.size());
    tri_hi_.resize(m.surface.size());
    edge_lo_.resize(edges_.size());
    edge_hi_.resize(edges_.size());
    vertex_box_.resize(ns);
    for (std::size_t t = 0; t < m.surface.size(); ++t) {
      triangle_box(t);
      tri_grid_.insert(std::int32_t(t), tri_lo_[t], tri_hi_[t]);
    }
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      edge_box(e);
      edge_grid_.insert(std::int32_t(e), edge_lo_[e], edge_hi_[e]);
    }
    for (std::size_t s = 0; s < ns; ++s) {
      vertex_box_[s] = r(m.first_surface_node() + std::int32_t(s));
      vertex_grid_.insert(std::int32_t(s), vertex_box_[s], vertex_box_[s]);
    }
    return;
  }
  // Moved features leave their old cells for their new ones.
  for (std::size_t t = 0; t < m.surface.size(); ++t)
    if (tri_hit_[t]) {
      tri_grid_.remove(std::int32_t(t), tri_lo_[t], tri_hi_[t]);
      triangle_box(t);
      tri_grid_.insert(std::int32_t(t), tri_lo_[t], tri_hi_[t]);
    }
  for (std::size_t e = 0; e < edges_.size(); ++e)
    if (edge_hit_[e]) {
      edge_grid_.remove(std::int32_t(e), edge_lo_[e], edge_hi_[e]);
      edge_box(e);
      edge_grid_.insert(std::int32_t(e), edge_lo_[e], edge_hi_[e]);
    }
  for (std::size_t s = 0; s < ns; ++s)
    if (moved_[s]) {
      vertex_grid_.remove(std::int32_t(s), vertex_box_[s], vertex_box_[s]);
      vertex_box_[s] = r(m.first_surface_node() + std::int32_t(s));
      vertex_grid_.insert(std::int32_t(s), vertex_box_[s], vertex_box_[s]);
    }
}

void ContactModel::update_candidates(bool all) {
  const TetMesh& m = mesh_;
  const double cutoff = params_.range + params_.skin;
  const std::int32_t first = m.first_surface_node();
  const std::size_t ns = std::size_t(m.nx) * m.ny;
  // The features with a moved node lose their pairs and look for new ones;
  // one that would leave the grid's z range makes the grid again.
  tri_hit_.assign(m.surface.size(), 1);
  edge_hit_.assign(edges_.size(), 1);
  if (!all) {
    for (std::size_t t = 0; t < m.surface.size(); ++t) {
      const auto& n = m.surface[t].node;
      tri_hit_[t] = moved_[n[0] - first] | moved_[n[1] - first] | moved_[n[2] - first];
    }
    for (std::size_t e = 0; e < edges_.size(); ++e)
      edge_hit_[e] = moved_[edges_[e].node[0] - first] | moved_[edges_[e].node[1] - first];
    for (std::size_t s = 0; s < ns && !all; ++s)
      if (moved_[s]) {
        const double z = built_at_[3 * s + 2];
        all = !std::isfinite(z) || !tri_grid_.covers_z(z - cutoff, z + cutoff);
      }
    if (all) {
      std::fill(tri_hit_.begin(), tri_hit_.end(), 1);
      std::fill(edge_hit_.begin(), edge_hit_.end(), 1);
      std::fill(moved_.begin(), moved_.end(), 1);
    }
  }
  if (all) {
    vt_.clear();
    ee_.clear();
    near_flag_.clear();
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
    // Kept pairs move down in place with their flags (vertex-triangle flags
    // first, then edge-edge).
    const std::size_t nvt = vt_.size();
    std::size_t kv = 0, ke = 0;
    for (std::size_t i = 0; i < nvt; ++i)
      if (!moved_[vt_[i].a - first] && !tri_hit_[vt_[i].b]) {
        near_flag_[kv] = near_flag_[i];
        vt_[kv++] = vt_[i];
      }
    for (std::size_t i = 0; i < ee_.size(); ++i)
      if (!edge_hit_[ee_[i].a] && !edge_hit_[ee_[i].b]) {
        near_flag_[kv + ke] = near_flag_[nvt + i];
        ee_[ke++] = ee_[i];
      }
    vt_.resize(kv);
    ee_.resize(ke);
    near_flag_.resize(kv + ke);
  }
  place_features(all);

  // Whether box b (moved to its image nearest box a) comes within the cutoff of box a.
  auto boxes_near = [&](const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
    const Vec3 shift = nearest_image(m, 0.5 * (blo + bhi), 0.5 * (alo + ahi)) - 0.5 * (blo + bhi);
    return ((blo + shift).array() <= ahi.array() + cutoff).all() &&
           ((bhi + shift).array() >= alo.array() - cutoff).all();
  };

  // New candidates within the cutoff that share no node. Threads gather into
  // their own lists; sorting afterwards makes the result independent of them.
  std::vector<Pair> new_vt, new_ee;
#pragma omp parallel
  {
    std::vector<Pair> vt, ee;
    // Features met in the query cells, once each: a stamp per feature
    // remembers the last query that took it.
    std::vector<std::int32_t> near;
    std::vector<std::int64_t> stamp(std::max({m.surface.size(), edges_.size(), ns}), -1);
    std::int64_t query = 0;
    auto gather = [&](const FeatureGrid& grid, const Vec3& lo, const Vec3& hi) {
      near.clear();
      ++query;
      grid.visit(lo, hi, [&](std::int32_t id) {
        if (stamp[id] != query) {
          stamp[id] = query;
          near.push_back(id);
        }
      });
    };
    auto try_vertex_triangle = [&](std::int32_t vertex, std::int32_t t_index) {
      const SurfaceTriangle& t = m.surface[t_index];
      if (t.node[0] == vertex || t.node[1] == vertex || t.node[2] == vertex) return;
      const Vec3& p = vertex_box_[vertex - first];
      if (!boxes_near(tri_lo_[t_index], tri_hi_[t_index], p, p)) return;
      if (pair_at(built_at_.data(), true, {vertex, t_index}, cutoff).distance < cutoff)
        vt.push_back({vertex, t_index});
    };
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t s = 0; s < std::int64_t(ns); ++s) {
      if (!moved_[std::size_t(s)]) continue;
      const Vec3& p = vertex_box_[std::size_t(s)];
      gather(tri_grid_, p.array() - cutoff, p.array() + cutoff);
      for (const std::int32_t t_index : near) try_vertex_triangle(first + std::int32_t(s), t_index);
    }
    // Unmoved vertices near moved triangles (none when all moved).
    if (!all) {
#pragma omp for schedule(dynamic, 16) nowait
      for (std::int64_t t = 0; t < std::int64_t(m.surface.size()); ++t) {
        if (!tri_hit_[std::size_t(t)]) continue;
        gather(vertex_grid_, tri_lo_[t].array() - cutoff, tri_hi_[t].array() + cutoff);
        for (const std::int32_t s : near)
          if (!moved_[std::size_t(s)]) try_vertex_triangle(first + s, std::int32_t(t));
      }
    }
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t e = 0; e < std::int64_t(edges_.size()); ++e) {
      if (!edge_hit_[std::size_t(e)]) continue;
      const SurfaceEdge& e1 = edges_[e];
      gather(edge_grid_, edge_lo_[e].array() - cutoff, edge_hi_[e].array() + cutoff);
      for (const std::int32_t other : near) {
        // A pair of two moved edges is taken from the first of them.
        if (edge_hit_[std::size_t(other)] && other <= std::int32_t(e)) continue;
        const SurfaceEdge& e2 = edges_[other];
        if (e1.node[0] == e2.node[0] || e1.node[0] == e2.node[1] || e1.node[1] == e2.node[0] ||
            e1.node[1] == e2.node[1])
          continue;
        if (!boxes_near(edge_lo_[e], edge_hi_[e], edge_lo_[other], edge_hi_[other])) continue;
        if (pair_at(built_at_.data(), false, {std::int32_t(e), other}, cutoff).distance < cutoff)
          ee.push_back(std::int32_t(e) < other ? Pair{std::int32_t(e), other}
                                               : Pair{other, std::int32_t(e)});
      }
    }
#pragma omp critical
    {
      new_vt.insert(new_vt.end(), vt.begin(), vt.end());
      new_ee.insert(new_ee.end(), ee.begin(), ee.end());
    }
  }
  // Sorted, without repeats, and merged with the kept pairs (none of which
  // has a moved feature, so the two lists are disjoint).
  auto before = [](Pair p, Pair q) { return p.a != q.a ? p.a < q.a : p.b < q.b; };
  auto same = [](Pair p, Pair q) { return p.a == q.a && p.b == q.b; };
  for (std::vector<Pair>* v : {&new_vt, &new_ee}) {
    std::sort(v->begin(), v->end(), before);
    v->erase(std::unique(v->begin(), v->end(), same), v->end());
  }
  // New pairs' near flags at the near reference, then all lists in order.
  std::vector<std::uint8_t> new_flag(new_vt.size() + new_ee.size());
  const double reach = params_.range + params_.near_skin;
  const std::int64_t nnew = std::int64_t(new_flag.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < nnew; ++i) {
    const bool is_vt = i < std::int64_t(new_vt.size());
    const Pair& q = is_vt ? new_vt[std::size_t(i)] : new_ee[std::size_t(i) - new_vt.size()];
    new_flag[std::size_t(i)] = pair_at(near_at_.data(), is_vt, q, reach).distance < reach;
  }
  std::vector<Pair> vt, ee;
  std::vector<std::uint8_t> flag;
  auto merge_into = [&](const std::vector<Pair>& a, const std::uint8_t* fa,
                        const std::vector<Pair>& b, const std::uint8_t* fb,
                        std::vector<Pair>& out) {
    for (std::size_t i = 0, j = 0; i < a.size() || j < b.size();)
      if (j == b.size() || (i < a.size() && before(a[i], b[j]))) {
        out.push_back(a[i]);
        flag.push_back(fa[i++]);
      } else {
        out.push_back(b[j]);
        flag.push_back(fb[j++]);
      }
  };
  merge_into(vt_, near_flag_.data(), new_vt, new_flag.data(), vt);
  merge_into(ee_, near_flag_.data() + vt_.size(), new_ee, new_flag.data() + new_vt.size(), ee);
  vt_.swap(vt);
  ee_.swap(ee);
  near_flag_.swap(flag);
}

void ContactModel::add_forces(const double* x, double* f, ContactTally* tally) {
  // Bring the candidate list and then the near list up to date with the
  // nodes that moved since their references were taken.
  const std::size_t s0 = 3 * std::size_t(mesh_.first_surface_node());
  const std::size_t ns = std::size_t(mesh_.nx) * mesh_.ny;
  bool changed = false;
  if (!built_) {
    built_ = true;
    built_at_.assign(x + s0, x + s0 + 3 * ns);
    near_at_ = built_at_;
    moved_.assign(ns, 1);
    update_candidates(true);
    update_near(true);
    changed = true;
  } else {
    if (const std::size_t n = departed(x, built_at_, params_.skin)) {
      update_candidates(n == ns);
      changed = true;
    }
    if (const std::size_t n = departed(x, near_at_, params_.near_skin)) {
      update_near(n == ns);
      changed = true;
    }
  }
  if (changed) {
    near_.clear();
    for (std::size_t i = 0; i < near_flag_.size(); ++i)
      if (near_flag_[i]) near_.push_back(std::int32_t(i));
  }
  const std::int64_t nvt = std::int64_t(vt_.size()), total = std::int64_t(near_.size());
  std::fill(in_contact_.begin(), in_contact_.end(), 0);

  // Each thread evaluates one contiguous run of the near pairs and keeps
  // those in range, so the runs taken in thread order are in pair order...
  // (Every list is cleared first: the team may be smaller than the maximum.)
  hits_.resize(std::size_t(omp_get_max_threads()));
  for (std::vector<Hit>& run : hits_) run.clear();
#pragma omp parallel
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    std::vector<Hit>& mine = hits_[std::size_t(t)];
    for (std::int64_t i = total * t / nt; i < total * (t + 1) / nt; ++i) {
      const PairContact r = evaluate_pair(x + s0, near_[std::size_t(i)], params_.range);
      if (r.distance < params_.range) mine.push_back({std::int32_t(i), r});
    }
  }
  // ...and are added to the nodes in that order, the same whatever the
  // thread count.
  double energy = 0.0;
  std::int64_t contacts = 0;
  const std::int32_t first = mesh_.first_surface_node();
  for (const std::vector<Hit>& run : hits_)
    for (const Hit& h : run) {
      std::int32_t nodes[4];
      const std::int64_t c = near_[std::size_t(h.near)];  // the candidate's index
      if (c < nvt) {
        const SurfaceTriangle& t = mesh_.surface[vt_[c].b];
        nodes[0] = vt_[c].a;
        nodes[1] = t.node[0];
        nodes[2] = t.node[1];
        nodes[3] = t.node[2];
      } else {
        const SurfaceEdge &e1 = edges_[ee_[c - nvt].a], &e2 = edges_[ee_[c - nvt].b];
        nodes[0] = e1.node[0];
        nodes[1] = e1.node[1];
        nodes[2] = e2.node[0];
        nodes[3] = e2.node[1];
      }
      for (int k = 0; k < 4; ++k) {
        Eigen::Map<Vec3>(f + 3 * std::size_t(nodes[k])) += h.result.force.col(k);
        in_contact_[nodes[k] - first] = 1;
      }
      energy += h.result.energy;
      ++contacts;
    }
  if (tally) {
    tally->energy = energy;
    tally->contacts = contacts;
  }
}

}  // namespace sulci
