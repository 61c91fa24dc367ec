#include "sim/contact/contact_model.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>

#include "sim/contact/surface_geometry.h"
#include "sim/contact/surface_intersections.h"
#include "sim/core/random.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

using Vec3 = Eigen::Vector3d;
using Pts = Eigen::Matrix<double, 3, 4>;
const ContactParams kParams{30.0, 1.0 / 3.0, 0.3};

// Central differences of a pair energy against its analytic forces.
template <class Energy>
void expect_forces_match_gradient(const Pts& x, const Pts& force, Energy&& energy,
                                  const char* what) {
  const double h = 1e-7;
  for (int v = 0; v < 4; ++v)
    for (int d = 0; d < 3; ++d) {
      Pts p = x, m = x;
      p(d, v) += h;
      m(d, v) -= h;
      const double fd = -(energy(p) - energy(m)) / (2 * h);
      EXPECT_NEAR(force(d, v), fd, 1e-5 * (1.0 + std::abs(fd)))
          << what << " vertex " << v << " dim " << d;
    }
}

double vt_energy(const Pts& x) {
  return vertex_triangle_contact(x.col(0), x.col(1), x.col(2), x.col(3), kParams).energy;
}
double ee_energy(const Pts& x) {
  return edge_edge_contact(x.col(0), x.col(1), x.col(2), x.col(3), kParams).energy;
}

Pts vertex_over_triangle(const Vec3& p) {
  Pts x;
  x.col(0) = p;
  x.col(1) = Vec3(0, 0, 0);
  x.col(2) = Vec3(1, 0, 0.1);
  x.col(3) = Vec3(0.2, 1, -0.05);
  return x;
}

TEST(ContactPenalty, EnergyAndSlopeOfThePenalty) {
  double mag;
  EXPECT_DOUBLE_EQ(contact_penalty(0.0, kParams, &mag), 30.0);
  EXPECT_DOUBLE_EQ(mag, 2.0 * 30.0 / kParams.range);
  EXPECT_DOUBLE_EQ(contact_penalty(kParams.range, kParams, &mag), 0.0);
  EXPECT_EQ(mag, 0.0);
  EXPECT_NEAR(contact_penalty(kParams.range / 2, kParams, &mag), 30.0 / 4, 1e-12);
}

TEST(ContactForces, VertexTriangleForcesAreMinusGradientInEveryRegion) {
  struct Case {
    Vec3 p;
    const char* region;
  } cases[] = {{{0.4, 0.3, 0.25}, "face interior"},
               {{0.5, -0.15, 0.1}, "edge"},
               {{-0.15, -0.1, 0.1}, "vertex"},
               {{0.3, 0.4, -0.2}, "face interior, below"}};
  for (const auto& c : cases) {
    const Pts x = vertex_over_triangle(c.p);
    const PairContact r = vertex_triangle_contact(x.col(0), x.col(1), x.col(2), x.col(3), kParams);
    ASSERT_LT(r.distance, kParams.range) << c.region;
    ASSERT_GT(r.energy, 0.0);
    expect_forces_match_gradient(x, r.force, vt_energy, c.region);
    EXPECT_LT(r.force.rowwise().sum().norm(), 1e-12) << "net force must vanish";
  }
}

TEST(ContactForces, EdgeEdgeForcesAreMinusGradientForCrossingEndpointAndNearlyParallelEdges) {
  struct Case {
    Vec3 p0, p1, q0, q1;
    const char* what;
  } cases[] = {
      {{0, 0, 0}, {1, 0, 0}, {0.5, -0.5, 0.2}, {0.4, 0.6, 0.25}, "crossing"},
      {{0, 0, 0}, {1, 0, 0}, {1.1, -0.5, 0.1}, {1.2, 0.6, 0.15}, "endpoint to interior"},
      {{0, 0, 0}, {1, 0, 0}, {1.1, 0.1, 0.1}, {2.0, 0.5, 0.1}, "endpoint to endpoint"},
      {{0, 0, 0}, {1, 0, 0}, {0.3, 0.2, 0.1}, {1.3, 0.21, 0.12}, "nearly parallel, overlapping"},
      {{0, 0, 0}, {1, 0, 0}, {1.1, 0.2, 0.0}, {2.1, 0.2, 0.0}, "parallel, end to end"},
      {{0, 0, 0}, {1, 0, 0}, {1.1, 0.2, 0.0}, {2.1, 0.22, 0.01}, "nearly parallel, end to end"},
  };
  for (const auto& c : cases) {
    Pts x;
    x << c.p0, c.p1, c.q0, c.q1;
    const PairContact r = edge_edge_contact(c.p0, c.p1, c.q0, c.q1, kParams);
    ASSERT_LT(r.distance, kParams.range) << c.what;
    expect_forces_match_gradient(x, r.force, ee_energy, c.what);
    EXPECT_LT(r.force.rowwise().sum().norm(), 1e-12);
  }
}

// Mirror-image edges across a closed sulcus are parallel, where the
// segments' distance has a kink. The pair's energy must still be
// differentiable there: one-sided slopes along random directions agree with
// each other and with the forces. (Unweighted, the slopes differed by up to
// the penalty's slope, and Newton stalled on such a kink.)
TEST(ContactForces, EdgeEdgeEnergyIsDifferentiableAtParallelEdges) {
  const Vec3 p0(0, 0, 0), p1(1, 0, 0), q0(0.3, 0.3, 0.05), q1(1.3, 0.3, 0.05);
  const PairContact at = edge_edge_contact(p0, p1, q0, q1, kParams);
  ASSERT_LT(at.distance, kParams.range);
  Pts x;
  x << p0, p1, q0, q1;
  SplitMix64 rng(11);
  // The gap between one-sided slopes: O(h) where the energy is smooth, the
  // jump of the slope at a kink.
  auto gap = [&](auto&& energy, const Pts& dir, double h) {
    const double e0 = energy(x);
    return (energy(x + h * dir) - e0) / h - (e0 - energy(x - h * dir)) / h;
  };
  auto raw = [&](const Pts& y) {
    const Eigen::Vector2d st = closest_points_of_segments(y.col(0), y.col(1), y.col(2), y.col(3));
    const Vec3 diff =
        (y.col(0) + st[0] * (y.col(1) - y.col(0))) - (y.col(2) + st[1] * (y.col(3) - y.col(2)));
    double m;
    return contact_penalty(diff.norm(), kParams, &m);
  };
  int kinked_penalties = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Pts dir;
    for (int v = 0; v < 4; ++v)
      dir.col(v) = Vec3(rng.symmetric(), rng.symmetric(), rng.symmetric());
    const double wide = gap(ee_energy, dir, 1e-7), narrow = gap(ee_energy, dir, 1e-9);
    EXPECT_LT(std::abs(narrow), 0.05 * std::abs(wide) + 1e-7) << "trial " << trial;
    const double h = 1e-9, slope = (ee_energy(x + h * dir) - ee_energy(x - h * dir)) / (2 * h);
    EXPECT_NEAR(slope, -(at.force.array() * dir.array()).sum(), 1e-6) << "trial " << trial;
    // The unweighted penalty has the kink, so the test looks at one.
    const double raw_wide = gap(raw, dir, 1e-7), raw_narrow = gap(raw, dir, 1e-9);
    if (std::abs(raw_narrow) > 1e-2 && std::abs(raw_narrow - raw_wide) < 1e-3 * std::abs(raw_wide))
      ++kinked_penalties;
  }
  EXPECT_GT(kinked_penalties, 10) << "the parallel configuration must be a kink of the distance";
}

TEST(SurfaceGeometry, ClosestPointsAgreeWithBruteForceSampling) {
  SplitMix64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 p, a, b, c, q0, q1;
    for (Vec3* v : {&p, &a, &b, &c, &q0, &q1})
      *v = Vec3(rng.symmetric(), rng.symmetric(), rng.symmetric());
    const Vec3 w = closest_point_on_triangle(p, a, b, c);
    const double d = (p - (w[0] * a + w[1] * b + w[2] * c)).norm();
    double best = 1e9;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; i + j <= 200; ++j) {
        const double u = i / 200.0, v = j / 200.0;
        best = std::min(best, (p - ((1 - u - v) * a + u * b + v * c)).norm());
      }
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GT(d, best - 2e-2);
    const Eigen::Vector2d st = closest_points_of_segments(a, b, q0, q1);
    const double ds = ((a + st[0] * (b - a)) - (q0 + st[1] * (q1 - q0))).norm();
    double best_s = 1e9;
    for (int i = 0; i <= 400; ++i)
      for (int j = 0; j <= 400; ++j)
        best_s =
            std::min(best_s, ((a + i / 400.0 * (b - a)) - (q0 + j / 400.0 * (q1 - q0))).norm());
    EXPECT_LE(ds, best_s + 1e-12);
    EXPECT_GT(ds, best_s - 1e-2);
  }
}

TEST(SurfaceGeometry, TriangleIntersectionTest) {
  const Vec3 t[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Vec3 piercing[3] = {{0.2, 0.2, -1}, {0.3, 0.2, 1}, {0.2, 0.4, 1}};
  const Vec3 above[3] = {{0.2, 0.2, 0.1}, {0.3, 0.2, 1}, {0.2, 0.4, 1}};
  const Vec3 beside[3] = {{2, 0, -1}, {2, 1, 1}, {3, 0, 1}};
  EXPECT_TRUE(triangles_intersect(t, piercing));
  EXPECT_FALSE(triangles_intersect(t, above));
  EXPECT_FALSE(triangles_intersect(t, beside));
}

TEST(ContactModel, SurfaceEdgesAreTheTriangulationEdges) {
  const TetMesh m = build_rect_lattice(8, 6, 3, 1.0);
  ContactModel c(m, kParams);
  EXPECT_EQ(c.edges().size(), 3u * 8 * 6);
  for (const SurfaceEdge& e : c.edges()) {
    const Vec3 a = Eigen::Map<const Vec3>(&m.rest[3 * e.node[0]]) + image_offset(m, e.image, 0);
    const Vec3 b = Eigen::Map<const Vec3>(&m.rest[3 * e.node[1]]) + image_offset(m, e.image, 1);
    const double len = (a - b).norm();
    EXPECT_TRUE(std::abs(len - 1.0) < 1e-12 || std::abs(len - std::sqrt(2.0)) < 1e-12) << len;
  }
}

TEST(ContactModel, FlatCompressedSurfaceHasNoContacts) {
  Simulation sim(testing::small_layer(8, 8, 4, 0.54, 1e-3));
  const Diagnostics d = sim.diagnostics();
  EXPECT_EQ(d.contacts, 0);
  EXPECT_EQ(d.contact_energy, 0.0);
  EXPECT_NEAR(d.energy / d.energy_ref, 1.0, 1e-6);
}

// A layer whose surface is folded by hand so that contacts exist on and
// across the periodic seam.
DynamicState folded_state(const Simulation& sim) {
  DynamicState st = sim.state();
  const TetMesh& m = sim.mesh();
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const int n = m.node_index(i, j, m.nz - 1);
      // A groove at i = nx-1 whose walls (i = nx-2 and i = 0) lean together
      // across the seam.
      const double ripple = 0.03 * j;
      if (i == m.nx - 1) st.x[3 * n + 2] -= 1.5 + ripple;
      if (i == m.nx - 2) {
        st.x[3 * n] += 0.75;
        st.x[3 * n + 2] -= 0.7 + ripple;
      }
      if (i == 0) {
        st.x[3 * n] -= 0.75;
        st.x[3 * n + 2] -= 0.7 - ripple;
      }
    }
  return st;
}

TEST(ContactModel, WholeModelForcesAreMinusGradientOnAFoldAcrossTheSeam) {
  Scenario s = testing::small_layer(8, 6, 4, 0.7, 0.0);
  Simulation sim(s);
  const DynamicState base = folded_state(sim);
  const TetMesh& m = sim.mesh();
  ContactModel c(m, ContactParams{30.0, 0.6, 0.3});
  std::vector<double> f(base.x.size(), 0.0);
  ContactTally tally;
  c.add_forces(base.x.data(), f.data(), &tally);
  ASSERT_GT(tally.contacts, 0);
  auto energy = [&](const std::vector<double>& x) {
    ContactModel fresh(m, c.params());
    std::vector<double> g(x.size(), 0.0);
    ContactTally t;
    fresh.add_forces(x.data(), g.data(), &t);
    return t.energy;
  };
  int checked = 0;
  for (int j = 0; j < m.ny; ++j)
    for (int i : {0, 1, m.nx - 3, m.nx - 2, m.nx - 1}) {
      const int n = m.node_index(i, j, m.nz - 1);
      for (int d = 0; d < 3; ++d) {
        std::vector<double> p = base.x, q = base.x;
        p[3 * n + d] += 1e-7;
        q[3 * n + d] -= 1e-7;
        const double fd = -(energy(p) - energy(q)) / 2e-7;
        EXPECT_NEAR(f[3 * n + d], fd, 1e-4 * (1.0 + std::abs(fd))) << "node " << n << " dim " << d;
        checked += std::abs(fd) > 1e-3;
      }
    }
  EXPECT_GT(checked, 10) << "the fold must load the seam nodes";
}

TEST(ContactModel, EnteringPairsArePastTheRangeAndWithinTheReach) {
  Scenario s = testing::small_layer(8, 6, 4, 0.7, 0.0);
  Simulation sim(s);
  const DynamicState base = folded_state(sim);
  ContactModel c(sim.mesh(), ContactParams{30.0, 0.6, 0.3, 0.1});
  std::vector<double> f(base.x.size(), 0.0);
  ContactTally tally;
  c.add_forces(base.x.data(), f.data(), &tally);
  ASSERT_GT(tally.contacts, 0);
  std::vector<ContactModel::PairInRange> entering, in_range;
  c.pairs_entering(base.x.data(), 0.6 + 0.1, entering);
  c.pairs_in_range(base.x.data(), in_range);
  ASSERT_GT(entering.size(), 0u) << "the fold must have pairs just past the range";
  for (const ContactModel::PairInRange& p : entering) {
    PairBatchResult r;
    evaluate_one_pair(p.vertex_triangle, p.corner, nullptr, r);
    EXPECT_GE(r.distance[0], 0.6);
    EXPECT_LT(r.distance[0], 0.7);
  }
  // A smaller reach keeps a subset; none of them is in range.
  std::vector<ContactModel::PairInRange> fewer;
  c.pairs_entering(base.x.data(), 0.6 + 0.05, fewer);
  EXPECT_LT(fewer.size(), entering.size());
  EXPECT_EQ(std::int64_t(in_range.size()), tally.contacts);
}

// Every pair in range, by brute force over all vertex-triangle and edge-edge
// pairs (nearest images as the model takes them): energy and count.
ContactTally brute_force_contacts(const TetMesh& m, const ContactModel& c,
                                  const std::vector<double>& x) {
  auto pos = [&](std::int32_t n, std::uint8_t image, int v) {
    return Vec3(Eigen::Map<const Vec3>(&x[3 * std::size_t(n)]) + image_offset(m, image, v));
  };
  auto nearest = [&](Vec3 p, const Vec3& ref) {
    p.x() -= m.box_x * std::floor((p.x() - ref.x()) / m.box_x + 0.5);
    p.y() -= m.box_y * std::floor((p.y() - ref.y()) / m.box_y + 0.5);
    return p;
  };
  ContactTally t;
  auto add = [&](const PairContact& r) {
    if (r.distance < c.params().range) {
      t.energy += r.energy;
      ++t.contacts;
    }
  };
  for (int n = m.first_surface_node(); n < m.num_nodes(); ++n)
    for (const SurfaceTriangle& tri : m.surface) {
      if (tri.node[0] == n || tri.node[1] == n || tri.node[2] == n) continue;
      const Vec3 a = pos(tri.node[0], tri.image, 0), b = pos(tri.node[1], tri.image, 1),
                 d = pos(tri.node[2], tri.image, 2);
      add(vertex_triangle_contact(nearest(pos(n, 0, 0), (a + b + d) / 3.0), a, b, d, c.params()));
    }
  const auto& edges = c.edges();
  for (std::size_t e = 0; e < edges.size(); ++e)
    for (std::size_t o = e + 1; o < edges.size(); ++o) {
      const SurfaceEdge &e1 = edges[e], &e2 = edges[o];
      if (e1.node[0] == e2.node[0] || e1.node[0] == e2.node[1] || e1.node[1] == e2.node[0] ||
          e1.node[1] == e2.node[1])
        continue;
      const Vec3 p0 = pos(e1.node[0], e1.image, 0), p1 = pos(e1.node[1], e1.image, 1);
      const Vec3 q0 = pos(e2.node[0], e2.image, 0), q1 = pos(e2.node[1], e2.image, 1);
      const Vec3 shift = nearest(0.5 * (q0 + q1), 0.5 * (p0 + p1)) - 0.5 * (q0 + q1);
      add(edge_edge_contact(p0, p1, q0 + shift, q1 + shift, c.params()));
    }
  return t;
}

// Evaluates the model on `steps` states, x moved by move(x) between them,
// each checked against brute force; appends each state's contact count.
template <class Move>
void check_against_brute_force(ContactModel& c, const TetMesh& m, std::vector<double>& x, int steps,
                               Move&& move, std::vector<std::int64_t>* contacts) {
  std::vector<double> f(x.size());
  for (int step = 0; step < steps; ++step) {
    ContactTally tally;
    c.add_forces(x.data(), f.data(), &tally);
    const ContactTally truth = brute_force_contacts(m, c, x);
    ASSERT_EQ(tally.contacts, truth.contacts) << "step " << step;
    ASSERT_NEAR(tally.energy, truth.energy, 1e-9 * (1.0 + truth.energy)) << "step " << step;
    contacts->push_back(truth.contacts);
    move(x);
  }
}

// A 12 x 10 x 4 layer folded across its seam and a contact model with a
// wide range, for the kept-list tests.
struct FoldedContact {
  Simulation sim{testing::small_layer(12, 10, 4, 0.7, 0.0)};
  std::vector<double> x = folded_state(sim).x;
  ContactModel model{sim.mesh(), ContactParams{30.0, 0.6, 0.3, 0.08}};
};

// The kept lists (candidates, and the near pairs evaluated each step) must
// miss no pair in range while the surface drifts as a whole and its nodes
// wander: each step against brute force, with the lists reused on some
// steps and refreshed on others.
TEST(ContactModel, KeptListsMissNoPairInRangeAsTheSurfaceMoves) {
  FoldedContact f;
  const TetMesh& m = f.sim.mesh();
  ContactModel& c = f.model;
  SplitMix64 rng(11);
  std::vector<std::int64_t> contacts;
  check_against_brute_force(
      c, m, f.x, 60,
      [&](std::vector<double>& y) {
        for (int n = m.first_surface_node(); n < m.num_nodes(); ++n) {
          y[3 * std::size_t(n)] += 0.31 + 0.012 * rng.symmetric();
          y[3 * std::size_t(n) + 1] -= 0.17 + 0.012 * rng.symmetric();
          y[3 * std::size_t(n) + 2] += 0.05 + 0.012 * rng.symmetric();
        }
      },
      &contacts);
  if (HasFatalFailure()) return;
  EXPECT_EQ(std::count_if(contacts.begin(), contacts.end(), [](std::int64_t k) { return k > 0; }),
            60);
  EXPECT_GT(c.near_refreshes(), 2);
  EXPECT_LT(c.near_refreshes(), 40);
  EXPECT_GE(c.rebuilds(), 1);
  EXPECT_LT(c.rebuilds(), c.near_refreshes());
}

// Local motion takes the partial path: a few nodes of the groove's walls
// jump each step (as sulcus walls close) while the rest drift together; the
// kept lists, updated only around the moved nodes, must still miss no pair.
TEST(ContactModel, PartialUpdatesMissNoPairInRangeAsAFewNodesMove) {
  FoldedContact f;
  const TetMesh& m = f.sim.mesh();
  ContactModel& c = f.model;
  SplitMix64 rng(5);
  std::vector<std::int64_t> contacts;
  check_against_brute_force(
      c, m, f.x, 80,
      [&](std::vector<double>& y) {
        for (int n = m.first_surface_node(); n < m.num_nodes(); ++n) {
          y[3 * std::size_t(n)] += 0.02;
          y[3 * std::size_t(n) + 1] -= 0.01;
        }
        for (int k = 0; k < 2; ++k) {
          const int columns[4] = {m.nx - 2, m.nx - 1, 0, 1};
          const int i = columns[int(rng.uniform() * 4) % 4];
          const int j = int(rng.uniform() * m.ny) % m.ny;
          const std::size_t n = 3 * std::size_t(m.node_index(i, j, m.nz - 1));
          // Walls lean into the groove: i = nx-2 moves to +x, i = 0 and 1 to -x.
          const double towards = (i == m.nx - 2) ? 1.0 : (i == m.nx - 1 ? 0.0 : -1.0);
          y[n] += 0.08 * towards + 0.04 * rng.symmetric();
          y[n + 1] += 0.06 * rng.symmetric();
          y[n + 2] += 0.06 * rng.symmetric();
        }
      },
      &contacts);
  if (HasFatalFailure()) return;
  EXPECT_EQ(c.rebuilds(), 1);
  EXPECT_GE(c.partial_updates(), 10);
  EXPECT_GT(*std::max_element(contacts.begin(), contacts.end()), contacts.front());
}

TEST(ContactModel, ForcesAreBitIdenticalWithOneAndTwoThreads) {
  Simulation sim(testing::small_layer(8, 6, 4, 0.7, 0.0));
  const DynamicState st = folded_state(sim);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    ContactModel c(sim.mesh(), ContactParams{30.0, 0.6, 0.3});
    std::vector<double> f(st.x.size(), 0.0);
    c.add_forces(st.x.data(), f.data(), nullptr);
    omp_set_num_threads(2);
    return f;
  };
  EXPECT_EQ(run(1), run(2));
}

// A folded layer and its copy scaled by s (lattice spacing a = s, every
// position times s) are the same body in other units: each energy, the
// contact penalty's too, is s^3 times the first's (a penalty of K a^2
// would give s^2, and refined lattices a 1/s times stiffer contact). The
// elastic energy and U_ref are the control: they scaled so before.
TEST(ContactModel, EnergiesScaleAsTheCubeOfTheLatticeSpacing) {
  Scenario s = testing::small_layer(8, 6, 4, 0.7, 0.0);
  s.contact.range = 0.6;
  Simulation unit(s);
  DynamicState st = folded_state(unit);
  unit.restore(st);
  const Diagnostics d1 = unit.diagnostics();
  ASSERT_GT(d1.contacts, 0);
  const double scale = 1.0 / 3.0;
  s.mesh.a = scale;
  Simulation scaled(s);
  for (double& x : st.x) x *= scale;
  scaled.restore(st);
  const Diagnostics d2 = scaled.diagnostics();
  const double cube = scale * scale * scale;
  EXPECT_EQ(d2.contacts, d1.contacts);
  EXPECT_NEAR(d2.contact_energy, cube * d1.contact_energy, 1e-10 * d2.contact_energy);
  EXPECT_NEAR(d2.energy, cube * d1.energy, 1e-10 * d2.energy);
  EXPECT_NEAR(d2.energy_ref, cube * d1.energy_ref, 1e-10 * d2.energy_ref);
}

// Sulcification from the perturbed homogeneous state: the energy drops below
// U_ref, sulci press their faces together, and the surface never passes
// through itself, while the same run without contact does.
TEST(ContactModel, SpontaneousSulciTouchWithoutInterpenetration) {
  Scenario s = testing::small_layer(24, 24, 7, 0.54, 0.02);
  Simulation with(s);
  with.advance(3000);
  const Diagnostics d = with.diagnostics();
  int flagged = 0;
  for (auto flag : with.contact_flags()) flagged += flag;
  EXPECT_LT(d.energy + d.contact_energy, 0.98 * d.energy_ref);
  EXPECT_GT(d.contacts, 20);
  EXPECT_GT(flagged, 0.05 * 24 * 24) << "contacts must cover a visible fraction of the surface";
  EXPECT_EQ(count_surface_intersections(with.mesh(), with.state().x.data()), 0);

  s.contact.enabled = false;
  Simulation without(s);
  without.advance(3000);
  EXPECT_GT(count_surface_intersections(without.mesh(), without.state().x.data()), 0);
}

}  // namespace
}  // namespace sulci
