#include "sim/contact_model.h"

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

Vec3 node_position(const double* x, std::int32_t n) {
  return Eigen::Map<const Vec3>(x + 3 * std::size_t(n));
}

// Vertex v of a feature, unwrapped by its image bits.
Vec3 feature_vertex(const TetMesh& m, const double* x, std::int32_t node, std::uint8_t image,
                    int v) {
  return node_position(x, node) + image_offset(m, image, v);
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

TriangleGeom triangle_geometry(const TetMesh& m, const double* x, const SurfaceTriangle& t) {
  TriangleGeom g;
  for (int k = 0; k < 3; ++k) g.v[k] = feature_vertex(m, x, t.node[k], t.image, k);
  return g;
}

EdgeGeom edge_geometry(const TetMesh& m, const double* x, const SurfaceEdge& e) {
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
PairGeom vertex_triangle_geometry(const TetMesh& m, const double* x, std::int32_t vertex,
                                  const SurfaceTriangle& t) {
  const TriangleGeom g = triangle_geometry(m, x, t);
  const Vec3 c = (g.v[0] + g.v[1] + g.v[2]) / 3.0;
  const Vec3 p = nearest_image(m, node_position(x, vertex), c);
  const double r2 = std::max(
      {(g.v[0] - c).squaredNorm(), (g.v[1] - c).squaredNorm(), (g.v[2] - c).squaredNorm()});
  return {{p, g.v[0], g.v[1], g.v[2]}, (p - c).norm() - std::sqrt(r2)};
}

// Edges p0-p1 and q0-q1: their midpoints' distance less both half-lengths.
PairGeom edge_edge_geometry(const TetMesh& m, const double* x, const SurfaceEdge& e1,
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

bool ContactModel::moved_past(const double* x, const std::vector<double>& at, double skin) const {
  // The two features of a pair share no node, and a motion common to all
  // nodes changes no distance: measured from the mean displacement u, a
  // pair's distance has shrunk by at most the sum of the two largest
  // |u_i - u| since `at` was taken.
  const std::size_t s0 = 3 * std::size_t(mesh_.first_surface_node());
  const std::size_t n = at.size() / 3;
  double mean[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3 * n; i += 3)
    for (int d = 0; d < 3; ++d) mean[d] += x[s0 + i + d] - at[i + d];
  for (double& m : mean) m /= double(std::max<std::size_t>(n, 1));
  double first = 0.0, second = 0.0;  // the two largest squared departures
  for (std::size_t i = 0; i < 3 * n; i += 3) {
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double u = x[s0 + i + d] - at[i + d] - mean[d];
      d2 += u * u;
    }
    if (!(d2 <= first)) {
      if (!std::isfinite(d2)) return true;
      second = first;
      first = d2;
    } else if (d2 > second) {
      second = d2;
    }
  }
  return std::sqrt(first) + std::sqrt(second) > skin;
}

PairContact ContactModel::evaluate(const double* x, std::int64_t i, double beyond) const {
  const std::int64_t nvt = std::int64_t(vt_.size());
  if (i < nvt) {
    const PairGeom g = vertex_triangle_geometry(mesh_, x, vt_[std::size_t(i)].a,
                                                mesh_.surface[std::size_t(vt_[std::size_t(i)].b)]);
    return g.lower < beyond ? vertex_triangle_contact(g.v[0], g.v[1], g.v[2], g.v[3], params_)
                            : far_apart();
  }
  const Pair& q = ee_[std::size_t(i - nvt)];
  const PairGeom g =
      edge_edge_geometry(mesh_, x, edges_[std::size_t(q.a)], edges_[std::size_t(q.b)]);
  return g.lower < beyond ? edge_edge_contact(g.v[0], g.v[1], g.v[2], g.v[3], params_)
                          : far_apart();
}

void ContactModel::refresh_near(const double* x) {
  // The candidates within range + near skin now: until the nodes move past
  // the near skin, no other candidate can come within range.
  const double reach = params_.range + params_.near_skin;
  const std::int64_t total = std::int64_t(vt_.size() + ee_.size());
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(total));
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < total; ++i)
    keep[std::size_t(i)] = evaluate(x, i, reach).distance < reach;
  near_.clear();
  for (std::int64_t i = 0; i < total; ++i)
    if (keep[std::size_t(i)]) near_.push_back(std::int32_t(i));
  const std::size_t s0 = 3 * std::size_t(mesh_.first_surface_node());
  near_at_.assign(x + s0, x + s0 + built_at_.size());
  near_built_ = true;
  ++near_refreshes_;
}

void ContactModel::rebuild(const double* x) {
  const TetMesh& m = mesh_;
  const double cutoff = params_.range + params_.skin;
  const std::size_t s0 = 3 * std::size_t(m.first_surface_node());
  const std::size_t ns = std::size_t(m.nx) * m.ny;
  built_at_.assign(x + s0, x + s0 + 3 * ns);
  vt_.clear();
  ee_.clear();
  built_ = true;
  ++rebuilds_;
  // Non-finite positions get no candidates; the simulation's fault check
  // rolls such a state back.
  for (double c : built_at_)
    if (!std::isfinite(c)) return;

  // A uniform grid over the periodic box (x, y) and the surface's z range.
  double zmin = 1e300, zmax = -1e300;
  for (std::size_t i = 0; i < ns; ++i) {
    zmin = std::min(zmin, built_at_[3 * i + 2]);
    zmax = std::max(zmax, built_at_[3 * i + 2]);
  }
  zmin -= 2 * cutoff;
  zmax += 2 * cutoff;
  // Cells of 2.5 cutoffs: measured fastest here (fewer cells per feature
  // and per query, against more features per cell).
  const double cell = 2.5 * cutoff;
  const int gx = std::max(1, int(m.box_x / cell)), gy = std::max(1, int(m.box_y / cell));
  const double cx = m.box_x / gx, cy = m.box_y / gy;
  // A runaway node (caught by the simulation's fault check) must not make the
  // grid explode: past a few million cells they grow taller instead.
  const double max_layers = std::max(16.0, 4.0e6 / (double(gx) * gy));
  const double cz = std::max(cell, (zmax - zmin) / max_layers);
  const int gz = std::max(1, int((zmax - zmin) / cz) + 1);
  auto wrap = [](long i, int n) { return int(((i % n) + n) % n); };
  auto cell_range = [&](Vec3 lo, Vec3 hi, auto&& visit) {
    const long x0 = long(std::floor(lo.x() / cx)),
               x1 = std::min(long(std::floor(hi.x() / cx)), x0 + gx - 1);
    const long y0 = long(std::floor(lo.y() / cy)),
               y1 = std::min(long(std::floor(hi.y() / cy)), y0 + gy - 1);
    const long z0 = std::max(0L, long(std::floor((lo.z() - zmin) / cz)));
    const long z1 = std::min(long(gz - 1), long(std::floor((hi.z() - zmin) / cz)));
    // Wrapped once per axis: a modulo per visited cell would dominate.
    const int wx0 = wrap(x0, gx), wy0 = wrap(y0, gy);
    for (long k = z0; k <= z1; ++k)
      for (int j = wy0, nj = 0; nj <= y1 - y0; ++nj, j = (j + 1 == gy ? 0 : j + 1)) {
        const std::int64_t row = (std::int64_t(k) * gy + j) * gx;
        for (int i = wx0, ni = 0; ni <= x1 - x0; ++ni, i = (i + 1 == gx ? 0 : i + 1))
          visit(row + i);
      }
  };

  // Cells -> triangles and cells -> edges (by their own boxes), as compressed
  // rows filled by a counting sort: deterministic and linear in size.
  const std::int64_t ncells = std::int64_t(gx) * gy * gz;
  struct CellIndex {
    std::vector<std::int32_t> start, items;
  };
  auto index_boxes = [&](std::size_t count, auto&& box_of) {
    CellIndex idx;
    idx.start.assign(ncells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        for (std::int64_t c = 0; c < ncells; ++c) idx.start[c + 1] += idx.start[c];
        idx.items.resize(idx.start[ncells]);
      }
      std::vector<std::int32_t> fill(pass == 1 ? idx.start.begin() : idx.start.end(),
                                     idx.start.end());
      for (std::size_t k = 0; k < count; ++k) {
        Vec3 lo, hi;
        box_of(k, lo, hi);
        cell_range(lo, hi, [&](std::int64_t c) {
          if (pass == 0)
            ++idx.start[c + 1];
          else
            idx.items[fill[c]++] = std::int32_t(k);
        });
      }
    }
    return idx;
  };
  // Feature boxes, unwrapped by their image bits; exact distances are only
  // computed for pairs whose boxes come within the cutoff.
  std::vector<Vec3> tri_lo(m.surface.size()), tri_hi(m.surface.size()), edge_lo(edges_.size()),
      edge_hi(edges_.size());
  for (std::size_t t = 0; t < m.surface.size(); ++t) {
    const TriangleGeom g = triangle_geometry(m, x, m.surface[t]);
    tri_lo[t] = g.v[0].cwiseMin(g.v[1]).cwiseMin(g.v[2]);
    tri_hi[t] = g.v[0].cwiseMax(g.v[1]).cwiseMax(g.v[2]);
  }
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const EdgeGeom g = edge_geometry(m, x, edges_[e]);
    edge_lo[e] = g.v[0].cwiseMin(g.v[1]);
    edge_hi[e] = g.v[0].cwiseMax(g.v[1]);
  }
  // Whether box b (moved to its image nearest box a) comes within the cutoff of box a.
  auto boxes_near = [&](const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
    const Vec3 shift = nearest_image(m, 0.5 * (blo + bhi), 0.5 * (alo + ahi)) - 0.5 * (blo + bhi);
    return ((blo + shift).array() <= ahi.array() + cutoff).all() &&
           ((bhi + shift).array() >= alo.array() - cutoff).all();
  };
  const CellIndex tri_cells = index_boxes(m.surface.size(), [&](std::size_t t, Vec3& lo, Vec3& hi) {
    lo = tri_lo[t];
    hi = tri_hi[t];
  });
  const CellIndex edge_cells = index_boxes(edges_.size(), [&](std::size_t e, Vec3& lo, Vec3& hi) {
    lo = edge_lo[e];
    hi = edge_hi[e];
  });
  auto items_in = [](const CellIndex& idx, std::int64_t c) {
    return std::pair{idx.items.begin() + idx.start[c], idx.items.begin() + idx.start[c + 1]};
  };

  // Candidates within the cutoff that share no node. Threads gather into
  // their own lists; sorting afterwards makes the result independent of them.
#pragma omp parallel
  {
    std::vector<Pair> vt, ee;
    // Features met in the query cells, once each: a stamp per feature
    // remembers the last query that took it.
    std::vector<std::int32_t> near;
    std::vector<std::int64_t> stamp(std::max(m.surface.size(), edges_.size()), -1);
    std::int64_t query = 0;
    auto gather = [&](const CellIndex& idx, const Vec3& lo, const Vec3& hi) {
      near.clear();
      ++query;
      cell_range(lo, hi, [&](std::int64_t c) {
        auto [first, last] = items_in(idx, c);
        for (auto it = first; it != last; ++it)
          if (stamp[*it] != query) {
            stamp[*it] = query;
            near.push_back(*it);
          }
      });
    };
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t s = 0; s < std::int64_t(ns); ++s) {
      const std::int32_t vertex = std::int32_t(m.first_surface_node() + s);
      const Vec3 p = node_position(x, vertex);
      gather(tri_cells, p.array() - cutoff, p.array() + cutoff);
      for (const std::int32_t t_index : near) {
        const SurfaceTriangle& t = m.surface[t_index];
        if (t.node[0] == vertex || t.node[1] == vertex || t.node[2] == vertex) continue;
        if (!boxes_near(tri_lo[t_index], tri_hi[t_index], p, p)) continue;
        const PairGeom g = vertex_triangle_geometry(m, x, vertex, t);
        if (g.lower < cutoff &&
            vertex_triangle_contact(g.v[0], g.v[1], g.v[2], g.v[3], params_).distance < cutoff)
          vt.push_back({vertex, t_index});
      }
    }
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t e = 0; e < std::int64_t(edges_.size()); ++e) {
      const SurfaceEdge& e1 = edges_[e];
      gather(edge_cells, edge_lo[e].array() - cutoff, edge_hi[e].array() + cutoff);
      for (const std::int32_t other : near) {
        if (other <= std::int32_t(e)) continue;
        const SurfaceEdge& e2 = edges_[other];
        if (e1.node[0] == e2.node[0] || e1.node[0] == e2.node[1] || e1.node[1] == e2.node[0] ||
            e1.node[1] == e2.node[1])
          continue;
        if (!boxes_near(edge_lo[e], edge_hi[e], edge_lo[other], edge_hi[other])) continue;
        const PairGeom g = edge_edge_geometry(m, x, e1, e2);
        if (g.lower < cutoff &&
            edge_edge_contact(g.v[0], g.v[1], g.v[2], g.v[3], params_).distance < cutoff)
          ee.push_back({std::int32_t(e), other});
      }
    }
#pragma omp critical
    {
      vt_.insert(vt_.end(), vt.begin(), vt.end());
      ee_.insert(ee_.end(), ee.begin(), ee.end());
    }
  }
  auto tidy = [](std::vector<Pair>& v) {
    std::sort(v.begin(), v.end(),
              [](Pair p, Pair q) { return p.a != q.a ? p.a < q.a : p.b < q.b; });
    v.erase(
        std::unique(v.begin(), v.end(), [](Pair p, Pair q) { return p.a == q.a && p.b == q.b; }),
        v.end());
  };
  tidy(vt_);
  tidy(ee_);
}

void ContactModel::add_forces(const double* x, double* f, ContactTally* tally) {
  if (!built_ || moved_past(x, built_at_, params_.skin)) {
    rebuild(x);
    near_built_ = false;
  }
  if (!near_built_ || moved_past(x, near_at_, params_.near_skin)) refresh_near(x);
  const std::int64_t nvt = std::int64_t(vt_.size()), total = std::int64_t(near_.size());
  pair_.resize(std::size_t(total));
  std::fill(in_contact_.begin(), in_contact_.end(), 0);

  // Each near pair's forces into its own slot, in parallel...
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < total; ++i)
    pair_[std::size_t(i)] = evaluate(x, near_[std::size_t(i)], params_.range);
  // ...then added to the nodes in pair order, the same whatever the thread count.
  double energy = 0.0;
  std::int64_t contacts = 0;
  const std::int32_t s0 = mesh_.first_surface_node();
  for (std::int64_t i = 0; i < total; ++i) {
    if (!(pair_[i].distance < params_.range)) continue;
    std::int32_t nodes[4];
    const std::int64_t c = near_[std::size_t(i)];  // the candidate's index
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
      Eigen::Map<Vec3>(f + 3 * std::size_t(nodes[k])) += pair_[i].force.col(k);
      in_contact_[nodes[k] - s0] = 1;
    }
    energy += pair_[i].energy;
    ++contacts;
  }
  if (tally) {
    tally->energy = energy;
    tally->contacts = contacts;
  }
}

}  // namespace sulci
