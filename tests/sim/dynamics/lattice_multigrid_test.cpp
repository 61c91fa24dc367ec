#include "sim/dynamics/lattice_multigrid.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sim/dynamics/newton_minimizer.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

// A lattice of nx x ny x (nz - 1) free nodes (periodic in x and y, the base
// layer clamped), each row's pattern its 27-point neighbourhood. Values: a
// vector Laplacian on the 7-point stencil (6 on the diagonal, -1 to each
// axis neighbour, a Dirichlet base), plus `groups` clusters of contact-like
// blocks `stiffness` g g^T on four nodes each (g a random unit 12-vector),
// coupling nodes far more strongly than the elastic ones.
struct TestLattice {
  int nx, ny, nz;
  std::int32_t node(int i, int j, int k) const {
    return std::int32_t((((k - 1) * ny + (j + ny) % ny) * nx) + (i + nx) % nx);
  }
  // Node m (0 to 7) of the 2 x 2 x 2 patch at (i, j, k).
  std::int32_t lat_node(int i, int j, int k, int m) const {
    return node(i + m % 2, j + (m / 2) % 2, k + m / 4);
  }
  BlockSparseMatrix matrix(double stiffness, int groups, unsigned seed) const {
    std::vector<std::vector<std::int32_t>> columns(std::size_t(nx * ny * (nz - 1)));
    for (int k = 1; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          std::vector<std::int32_t>& c = columns[std::size_t(node(i, j, k))];
          for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
              for (int di = -1; di <= 1; ++di)
                if (k + dk >= 1 && k + dk < nz) c.push_back(node(i + di, j + dj, k + dk));
          std::sort(c.begin(), c.end());
          c.erase(std::unique(c.begin(), c.end()), c.end());
        }
    BlockSparseMatrix a;
    a.set_pattern(columns);
    auto add = [&](std::int32_t p, std::int32_t q, int r, int s, double v) {
      a.block(p, q)[3 * r + s] += v;
    };
    for (int k = 1; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::int32_t p = node(i, j, k);
          for (int d = 0; d < 3; ++d) add(p, p, d, d, 6.0);
          const int nb[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
          for (const auto& o : nb)
            if (k + o[2] >= 1 && k + o[2] < nz)
              for (int d = 0; d < 3; ++d) add(p, node(i + o[0], j + o[1], k + o[2]), d, d, -1.0);
        }
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    std::uniform_int_distribution<int> pick_i(0, nx - 1), pick_j(0, ny - 1), pick_k(1, nz - 2);
    // Each cluster: 30 vertex-triangle pairs across one fold, a vertex of a
    // 2 x 2 patch's upper layer against three nodes of its lower layer, all
    // along the fold's normal n: g = (n, -w1 n, -w2 n, -w3 n) with
    // barycentric weights w, the Gauss-Newton block of a pair in range. Their
    // forces are coherent, so the cluster's rows couple as one.
    std::uniform_int_distribution<int> corner(0, 3);
    std::uniform_real_distribution<double> unit(0.05, 1.0);
    for (int g = 0; g < groups; ++g) {
      const int i = pick_i(rng), j = pick_j(rng), k = pick_k(rng);
      Eigen::Vector3d normal_dir(normal(rng), normal(rng), normal(rng));
      normal_dir.normalize();
      for (int pair = 0; pair < 30; ++pair) {
        const int skip = corner(rng);
        std::int32_t n[4];
        n[0] = lat_node(i, j, k, 4 + corner(rng));
        for (int c = 0, m = 0; m < 4; ++m)
          if (m != skip) n[1 + c++] = lat_node(i, j, k, m);
        double w[3] = {unit(rng), unit(rng), unit(rng)};
        const double total = w[0] + w[1] + w[2];
        double v[12];
        for (int d = 0; d < 3; ++d) {
          v[d] = normal_dir(d);
          for (int c = 0; c < 3; ++c) v[3 * (c + 1) + d] = -w[c] / total * normal_dir(d);
        }
        for (int p = 0; p < 4; ++p)
          for (int q = 0; q < 4; ++q)
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c)
                add(n[p], n[q], r, c, stiffness * v[3 * p + r] * v[3 * q + c]);
      }
    }
    return a;
  }
};

// The V-cycle applied to random vectors and to vectors on single nodes:
// the smallest r^T B r / r^T r and the largest asymmetry |u^T B v - v^T B u|.
struct CycleProbe {
  double lowest = 1e300, asymmetry = 0.0;
};
CycleProbe probe_cycle(LatticeMultigrid& mg, std::int32_t rows, unsigned seed) {
  const std::size_t n = 3 * std::size_t(rows);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  CycleProbe out;
  std::vector<double> r(n), z(n), u(n), bu(n);
  auto dot = [](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
  };
  // 40 random vectors, then one on each of 200 nodes (every tenth or so).
  const std::int32_t stride = std::max<std::int32_t>(1, rows / 200);
  for (std::int32_t t = 0; t < 40 + rows / stride; ++t) {
    std::fill(r.begin(), r.end(), 0.0);
    if (t < 40) {
      for (double& x : r) x = normal(rng);
    } else {
      const std::size_t node = std::size_t((t - 40) * stride);
      for (std::size_t d = 0; d < 3; ++d) r[3 * node + d] = normal(rng);
    }
    mg.apply(r.data(), z.data());
    out.lowest = std::min(out.lowest, dot(r, z) / dot(r, r));
    if (t < 40) {
      if (t > 0) {
        const double a = dot(u, z), b = dot(r, bu);
        out.asymmetry = std::max(out.asymmetry, std::abs(a - b) / std::max(std::abs(a), 1e-300));
      }
      u = r;
      bu = z;
    }
  }
  return out;
}

TEST(LatticeMultigrid, VCycleIsSymmetricPositiveDefiniteOnTheElasticStencil) {
  const TestLattice lat{16, 16, 9};
  const BlockSparseMatrix a = lat.matrix(0.0, 0, 1);
  LatticeMultigrid mg(lat.nx, lat.ny, lat.nz);
  ASSERT_GE(mg.levels(), 2);
  mg.setup(a);
  const CycleProbe p = probe_cycle(mg, a.rows(), 2);
  EXPECT_GT(p.lowest, 0.0);
  EXPECT_LT(p.asymmetry, 1e-10);
}

TEST(LatticeMultigrid, VCycleStaysPositiveDefiniteWhereContactBlocksCoupleNodesStrongly) {
  // Pairs ten thousand times stiffer than the elastic stencil: plain damped
  // Jacobi (damping 0.6) amplifies their rows' modes, which made the V-cycle
  // indefinite and left the Newton minimizer with directions almost
  // orthogonal to the force on sulcified states.
  const TestLattice lat{16, 16, 9};
  for (const unsigned seed : {3u, 4u, 5u}) {
    const BlockSparseMatrix a = lat.matrix(1e4, 8, seed);
    LatticeMultigrid mg(lat.nx, lat.ny, lat.nz);
    mg.setup(a);
    const CycleProbe p = probe_cycle(mg, a.rows(), seed + 10);
    EXPECT_GT(p.lowest, 0.0) << "seed " << seed;
    EXPECT_LT(p.asymmetry, 1e-10) << "seed " << seed;
  }
}

TEST(LatticeMultigrid, PreconditionedCgConvergesOnStronglyCoupledRows) {
  // CG with the V-cycle solves A s = b to 1e-8 in far fewer iterations than
  // the unknowns, coupled rows and all.
  const TestLattice lat{16, 16, 9};
  const BlockSparseMatrix a = lat.matrix(1e4, 8, 7);
  LatticeMultigrid mg(lat.nx, lat.ny, lat.nz);
  mg.setup(a);
  const std::size_t n = 3 * std::size_t(a.rows());
  std::mt19937 rng(8);
  std::normal_distribution<double> normal;
  std::vector<double> b(n), s(n, 0.0), r(n), z(n), p(n), q(n);
  for (double& x : b) x = normal(rng);
  r = b;
  mg.apply(r.data(), z.data());
  p = z;
  double rz = ordered_dot(r.data(), z.data(), std::int64_t(n));
  const double target = 1e-16 * ordered_dot(b.data(), b.data(), std::int64_t(n));
  int it = 0;
  for (; it < 300; ++it) {
    a.multiply(p.data(), q.data());
    const double pq = ordered_dot(p.data(), q.data(), std::int64_t(n));
    ASSERT_GT(pq, 0.0);
    const double alpha = rz / pq;
    for (std::size_t i = 0; i < n; ++i) {
      s[i] += alpha * p[i];
      r[i] -= alpha * q[i];
    }
    if (ordered_dot(r.data(), r.data(), std::int64_t(n)) <= target) break;
    mg.apply(r.data(), z.data());
    const double next = ordered_dot(r.data(), z.data(), std::int64_t(n));
    ASSERT_GT(next, 0.0) << "the preconditioner is not positive at iteration " << it;
    for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + next / rz * p[i];
    rz = next;
  }
  EXPECT_LT(it, 100) << "CG iterations";
  std::printf("preconditioned CG on the coupled lattice: %d iterations to 1e-8\n", it + 1);
}

// lambda_max(D^-1 A) of a level, by many power iterations (D its diagonal
// blocks): the quantity the sweeps' convergence depends on.
double largest_scaled_eigenvalue(const BlockSparseMatrix& a) {
  const std::size_t n = 3 * std::size_t(a.rows());
  std::vector<double> v(n), av(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::cos(0.7 * double(i) + 0.1);
  double lambda = 0.0;
  for (int it = 0; it < 600; ++it) {
    a.multiply(v.data(), av.data());
    double vdv = 0.0, vav = 0.0, norm = 0.0;
    for (std::int32_t i = 0; i < a.rows(); ++i) {
      const Eigen::Matrix3d d =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.diagonal(i));
      const Eigen::Vector3d vi(v[3 * std::size_t(i)], v[3 * std::size_t(i) + 1],
                               v[3 * std::size_t(i) + 2]);
      const Eigen::Vector3d ai(av[3 * std::size_t(i)], av[3 * std::size_t(i) + 1],
                               av[3 * std::size_t(i) + 2]);
      vdv += vi.dot(d * vi);
      vav += vi.dot(ai);
      const Eigen::Vector3d w = d.ldlt().solve(ai);
      for (int r = 0; r < 3; ++r) av[3 * std::size_t(i) + std::size_t(r)] = w(r);
      norm += w.squaredNorm();
    }
    lambda = std::max(lambda, vav / vdv);
    for (std::size_t i = 0; i < n; ++i) v[i] = av[i] / std::sqrt(norm);
  }
  return lambda;
}

TEST(LatticeMultigrid, EveryLevelsSweepsConvergeOnACompressedLayersHessian) {
  // The exact Hessian of a 32 x 32 x 13 layer at lambda 0.6 (K = 30 mu, below
  // the Biot point, so positive definite). Its Galerkin levels have
  // lambda_max(D^-1 A) above 2 / 0.6, where the former fixed damping of 0.6
  // made the sweeps diverge; each level's own damping must keep
  // damping * lambda_max below 2.
  Scenario s = testing::small_layer(32, 32, 13, 0.6, 0.0);
  s.dynamics.integrator = Integrator::kNewton;
  Simulation sim(s);
  const TetMesh& mesh = sim.mesh();
  NewtonMinimizer newton(mesh);
  const EnergyTerms terms{&mesh, &sim.grown_shapes(), NeoHookean{s.material.mu, s.material.K},
                          nullptr, nullptr};
  NewtonMinimizer::Evaluation ev;
  newton.evaluate(terms, sim.state().x.data(), ev);
  newton.assemble(terms, sim.state().x.data());
  LatticeMultigrid mg(mesh.nx, mesh.ny, mesh.nz);
  ASSERT_GE(mg.levels(), 3);
  mg.setup(newton.hessian());
  bool fixed_damping_diverges = false;
  for (int l = 0; l + 1 < mg.levels(); ++l) {
    const double lambda = largest_scaled_eigenvalue(mg.matrix(l));
    std::printf("level %d: lambda_max(D^-1 A) %.3f, damping %.3f, damping * lambda %.3f\n", l,
                lambda, mg.damping(l), mg.damping(l) * lambda);
    EXPECT_LT(mg.damping(l) * lambda, 2.0) << "level " << l;
    EXPECT_LE(mg.damping(l), LatticeMultigrid::kDamping);
    fixed_damping_diverges = fixed_damping_diverges || LatticeMultigrid::kDamping * lambda > 2.0;
  }
  EXPECT_TRUE(fixed_damping_diverges) << "no level where the fixed damping would fail: the test "
                                         "does not exercise the bound";
}

}  // namespace
}  // namespace sulci
