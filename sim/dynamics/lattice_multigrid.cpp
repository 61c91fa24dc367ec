#include "sim/dynamics/lattice_multigrid.h"

#include <omp.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>

namespace sulci {

namespace {

// How one lattice direction coarsens: the coarse count and, per fine index,
// up to two coarse indices with weights (-1: none).
struct Axis {
  int coarse = 0;
  std::vector<std::array<std::pair<int, double>, 2>> from;
};

Axis identity_axis(int n) {
  Axis a;
  a.coarse = n;
  for (int i = 0; i < n; ++i) a.from.push_back({{{i, 1.0}, {-1, 0.0}}});
  return a;
}

// Periodic: the even indices stay; odd ones interpolate their two
// neighbours (with n odd the last even index neighbours index 0).
Axis periodic_axis(int n) {
  if (n < 6) return identity_axis(n);
  Axis a;
  a.coarse = (n + 1) / 2;
  for (int i = 0; i < n; ++i)
    if (i % 2 == 0)
      a.from.push_back({{{i / 2, 1.0}, {-1, 0.0}}});
    else
      a.from.push_back({{{(i - 1) / 2, 0.5}, {((i + 1) % n) / 2, 0.5}}});
  return a;
}

// Bounded (z): indices 0, 2, 4 ... and the last stay; others interpolate
// linearly between the kept ones on either side.
Axis bounded_axis(int n) {
  if (n < 4) return identity_axis(n);
  std::vector<int> kept;
  for (int i = 0; i < n; i += 2) kept.push_back(i);
  if (kept.back() != n - 1) kept.push_back(n - 1);
  Axis a;
  a.coarse = int(kept.size());
  for (int i = 0; i < n; ++i) {
    const int hi = int(std::lower_bound(kept.begin(), kept.end(), i) - kept.begin());
    if (kept[std::size_t(hi)] == i) {
      a.from.push_back({{{hi, 1.0}, {-1, 0.0}}});
      continue;
    }
    const double lo_i = kept[std::size_t(hi - 1)], hi_i = kept[std::size_t(hi)];
    a.from.push_back({{{hi - 1, (hi_i - i) / (hi_i - lo_i)}, {hi, (i - lo_i) / (hi_i - lo_i)}}});
  }
  return a;
}

// 3 x 3 inverse of a row-major block; a singular block gets a regularised one.
void invert_block(const double* b, double* out) {
  Eigen::Matrix3d m = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(b);
  const double scale = std::max(m.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  if (!(std::abs(m.determinant()) > 1e-12 * scale * scale * scale))
    m.diagonal().array() += 1e-6 * scale;
  const Eigen::Matrix3d inv = m.inverse();
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> dst(out);
  dst = inv;
}

// The largest eigenvalue of D^-1 A (D the diagonal blocks, `inverse` their
// inverses), estimated from below by `steps` steps of Lanczos in the D inner
// product (D^-1 A is self-adjoint there) from a fixed pseudo-random start:
// the largest Ritz value, which approaches the top of a dense spectrum far
// faster than power iteration. Deterministic (ordered sums) on any thread
// count.
double largest_scaled_eigenvalue(const BlockSparseMatrix& a, const std::vector<double>& inverse,
                                 int steps) {
  const std::int32_t n = a.rows();
  const std::int64_t size = 3 * std::int64_t(n);
  const std::size_t length = static_cast<std::size_t>(size);
  std::vector<double> q(length), previous(length, 0.0), aq(length), w(length), dw(length);
  // y = D x or y = D^-1 x, block by block.
  auto blocks = [n](const double* m, std::size_t stride, const double* x, double* y) {
#pragma omp parallel for schedule(static)
    for (std::int32_t i = 0; i < n; ++i) {
      const double* b = m + stride * std::size_t(i);
      const std::size_t o = 3 * std::size_t(i);
      for (std::size_t r = 0; r < 3; ++r)
        y[o + r] = b[3 * r] * x[o] + b[3 * r + 1] * x[o + 1] + b[3 * r + 2] * x[o + 2];
    }
  };
  std::vector<double> diagonal(9 * std::size_t(n));
  for (std::int32_t i = 0; i < n; ++i)
    std::copy_n(a.diagonal(i), 9, diagonal.data() + 9 * std::size_t(i));
  // A start with every mode in it: a hash of the index.
  for (std::int64_t i = 0; i < size; ++i) {
    std::uint64_t h = std::uint64_t(i) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    q[std::size_t(i)] = double(h >> 11) / double(1ull << 53) - 0.5;
  }
  blocks(diagonal.data(), 9, q.data(), dw.data());
  double norm = std::sqrt(ordered_dot(q.data(), dw.data(), size));
  if (!(norm > 0.0)) return 0.0;
  for (double& v : q) v /= norm;
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(steps), beta = Eigen::VectorXd::Zero(steps);
  Eigen::Index k = 0;
  double beta_prev = 0.0;
  for (int j = 0; j < steps; ++j) {
    a.multiply(q.data(), aq.data());
    const double aj = ordered_dot(q.data(), aq.data(), size);  // <D^-1 A q, q>_D
    blocks(inverse.data(), 9, aq.data(), w.data());
    for (std::int64_t i = 0; i < size; ++i)
      w[std::size_t(i)] -= aj * q[std::size_t(i)] + beta_prev * previous[std::size_t(i)];
    alpha(k++) = aj;
    blocks(diagonal.data(), 9, w.data(), dw.data());
    const double bj = std::sqrt(std::max(0.0, ordered_dot(w.data(), dw.data(), size)));
    if (!(bj > 1e-12 * std::abs(aj))) break;
    beta(k - 1) = bj;
    for (std::size_t i = 0; i < length; ++i) {
      previous[i] = q[i];
      q[i] = w[i] / bj;
    }
    beta_prev = bj;
  }
  if (k == 0) return 0.0;
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    t(i, i) = alpha(i);
    if (i + 1 < k) t(i, i + 1) = t(i + 1, i) = beta(i);
  }
  // The top Ritz value, a lower bound: 8 steps came within 3 % of the top on
  // the test's levels, and the damping's bound leaves 17 % (1.8 / 1.05 < 2).
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(t, Eigen::EigenvaluesOnly)
      .eigenvalues()(k - 1);
}

}  // namespace

struct LatticeMultigrid::CoarseSolver {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::VectorXd rhs, sol;
};

LatticeMultigrid::LatticeMultigrid(int nx, int ny, int nz) : coarse_(new CoarseSolver) {
  levels_.emplace_back();
  levels_.back().nx = nx;
  levels_.back().ny = ny;
  levels_.back().nz = nz;
  while (true) {
    Level& f = levels_.back();
    const std::int32_t free_nodes = std::int32_t(f.nx) * f.ny * (f.nz - 1);
    if (free_nodes <= kCoarsestNodes) break;
    const Axis ax = periodic_axis(f.nx), ay = periodic_axis(f.ny), az = bounded_axis(f.nz);
    if (ax.coarse == f.nx && ay.coarse == f.ny && az.coarse == f.nz) break;
    // Fine free node (i, j, k >= 1) from the coarse free nodes (k >= 1): the
    // tensor product of the three directions' weights, coarse k = 0 (the
    // clamped base) dropped.
    f.prolong.assign(std::size_t(free_nodes), {});
    for (int k = 1; k < f.nz; ++k)
      for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i < f.nx; ++i) {
          Weights& w = f.prolong[std::size_t(((k - 1) * f.ny + j) * f.nx + i)];
          for (const auto& [ck, wk] : az.from[std::size_t(k)]) {
            if (ck < 1) continue;
            for (const auto& [cj, wj] : ay.from[std::size_t(j)]) {
              if (cj < 0) continue;
              for (const auto& [ci, wi] : ax.from[std::size_t(i)]) {
                if (ci < 0) continue;
                w.node[std::size_t(w.count)] = ((ck - 1) * ay.coarse + cj) * ax.coarse + ci;
                w.weight[std::size_t(w.count)] = wi * wj * wk;
                ++w.count;
              }
            }
          }
        }
    const std::int32_t coarse_nodes = std::int32_t(ax.coarse) * ay.coarse * (az.coarse - 1);
    // The transpose, in fine-node order within each coarse node.
    std::vector<std::int64_t> start(std::size_t(coarse_nodes) + 1, 0);
    for (const Weights& w : f.prolong)
      for (int e = 0; e < w.count; ++e) ++start[std::size_t(w.node[std::size_t(e)]) + 1];
    for (std::size_t c = 0; c < std::size_t(coarse_nodes); ++c) start[c + 1] += start[c];
    std::vector<std::pair<std::int32_t, double>> from(std::size_t(start.back()));
    std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
    for (std::int32_t n = 0; n < free_nodes; ++n) {
      const Weights& w = f.prolong[std::size_t(n)];
      for (int e = 0; e < w.count; ++e)
        from[std::size_t(fill[std::size_t(w.node[std::size_t(e)])]++)] = {n,
                                                                          w.weight[std::size_t(e)]};
    }
    f.restrict_start = std::move(start);
    f.restrict_from = std::move(from);
    Level c;
    c.nx = ax.coarse;
    c.ny = ay.coarse;
    c.nz = az.coarse;
    levels_.push_back(std::move(c));
  }
}

LatticeMultigrid::~LatticeMultigrid() = default;

std::int32_t LatticeMultigrid::nodes(int level) const {
  const Level& l = levels_[std::size_t(level)];
  return std::int32_t(l.nx) * l.ny * (l.nz - 1);
}

void LatticeMultigrid::build_galerkin(const Level& fine, Level& coarse) {
  // Row I of P^T A P: for each fine node i restricted to I and each block
  // A(i, j), the coarse nodes J that j interpolates from. Rows are built
  // independently (each thread with its own accumulator), so the sums
  // follow a fixed order.
  const BlockSparseMatrix& A = *fine.matrix;
  const std::int32_t nc = std::int32_t(fine.restrict_start.size()) - 1;
  std::vector<std::vector<std::int32_t>> cols(static_cast<std::size_t>(nc));
  std::vector<std::vector<double>> vals(static_cast<std::size_t>(nc));
#pragma omp parallel
  {
    std::vector<std::int32_t> slot(std::size_t(nc), -1);
    std::vector<std::int32_t> touched;
    std::vector<double> acc;
#pragma omp for schedule(dynamic, 64)
    for (std::int32_t I = 0; I < nc; ++I) {
      touched.clear();
      acc.clear();
      for (std::int64_t e = fine.restrict_start[std::size_t(I)];
           e < fine.restrict_start[std::size_t(I) + 1]; ++e) {
        const auto [i, wi] = fine.restrict_from[std::size_t(e)];
        for (std::int64_t k = A.row_start()[std::size_t(i)]; k < A.row_start()[std::size_t(i) + 1];
             ++k) {
          const double* b = A.value(k);
          const Weights& pj = fine.prolong[std::size_t(A.column()[std::size_t(k)])];
          for (int q = 0; q < pj.count; ++q) {
            const std::int32_t J = pj.node[std::size_t(q)];
            std::int32_t& s = slot[std::size_t(J)];
            if (s < 0) {
              s = std::int32_t(touched.size());
              touched.push_back(J);
              acc.resize(acc.size() + 9, 0.0);
            }
            const double w = wi * pj.weight[std::size_t(q)];
            double* out = acc.data() + 9 * std::size_t(s);
            for (int m = 0; m < 9; ++m) out[m] += w * b[m];
          }
        }
      }
      // Columns sorted; the values follow them.
      std::vector<std::int32_t> order(touched.size());
      for (std::size_t m = 0; m < order.size(); ++m) order[m] = std::int32_t(m);
      std::sort(order.begin(), order.end(), [&](std::int32_t p, std::int32_t q) {
        return touched[std::size_t(p)] < touched[std::size_t(q)];
      });
      std::vector<std::int32_t>& c = cols[std::size_t(I)];
      std::vector<double>& v = vals[std::size_t(I)];
      c.resize(order.size());
      v.resize(9 * order.size());
      for (std::size_t m = 0; m < order.size(); ++m) {
        c[m] = touched[std::size_t(order[m])];
        std::copy_n(acc.data() + 9 * std::size_t(order[m]), 9, v.data() + 9 * m);
      }
      for (const std::int32_t J : touched) slot[std::size_t(J)] = -1;
    }
  }
  coarse.own.set_pattern(cols);
  std::int64_t k = 0;
  for (std::size_t I = 0; I < cols.size(); ++I)
    for (std::size_t m = 0; m < cols[I].size(); ++m, ++k)
      std::copy_n(vals[I].data() + 9 * m, 9, coarse.own.value(k));
  coarse.matrix = &coarse.own;
}

void LatticeMultigrid::setup(const BlockSparseMatrix& fine) {
  levels_[0].matrix = &fine;
  for (std::size_t l = 1; l < levels_.size(); ++l) build_galerkin(levels_[l - 1], levels_[l]);
  for (Level& l : levels_) {
    const std::int32_t n = l.matrix->rows();
    l.inverse_diagonal.resize(9 * std::size_t(n));
#pragma omp parallel for schedule(static)
    for (std::int32_t i = 0; i < n; ++i)
      invert_block(l.matrix->diagonal(i), l.inverse_diagonal.data() + 9 * std::size_t(i));
    // A sweep multiplies an eigenmode of D^-1 A with eigenvalue lambda by
    // 1 - w lambda, so it converges only while w lambda_max < 2. The fixed
    // damping 0.6 broke that on the coarse levels (lambda_max 3.5 to 5.5
    // there on compressed layers with K = 30 mu): on a sulcified h = 24 a
    // state CG on the projected Hessian took 1260 iterations instead of
    // 228, and Newton's truncated directions came out almost orthogonal to
    // the force, so it stalled. The damping stays 0.6 where that converges.
    const double lambda = largest_scaled_eigenvalue(*l.matrix, l.inverse_diagonal, kLanczosSteps);
    // No finite positive estimate (an empty or zero level): the default.
    l.damping = std::isfinite(lambda) && lambda > 0.0
                    ? std::min(kDamping, kSweepBound / (kEigenvalueMargin * lambda))
                    : kDamping;
    l.x.assign(3 * std::size_t(n), 0.0);
    l.b.assign(3 * std::size_t(n), 0.0);
    l.r.assign(3 * std::size_t(n), 0.0);
  }
  // The coarsest operator as a scalar sparse matrix, factorised once per
  // setup; a small shift keeps it definite where projections left it
  // singular.
  const BlockSparseMatrix& A = *levels_.back().matrix;
  std::vector<Eigen::Triplet<double>> t;
  double trace = 0.0;
  for (std::int32_t i = 0; i < A.rows(); ++i)
    for (int d = 0; d < 3; ++d) trace += A.diagonal(i)[4 * d];
  const double shift = 1e-10 * trace / std::max(1, 3 * A.rows());
  for (std::int32_t i = 0; i < A.rows(); ++i)
    for (std::int64_t k = A.row_start()[std::size_t(i)]; k < A.row_start()[std::size_t(i) + 1];
         ++k) {
      const std::int32_t j = A.column()[std::size_t(k)];
      const double* b = A.value(k);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double v = b[3 * r + c] + (i == j && r == c ? shift : 0.0);
          if (v != 0.0) t.emplace_back(3 * i + r, 3 * j + c, v);
        }
    }
  Eigen::SparseMatrix<double> m(3 * A.rows(), 3 * A.rows());
  m.setFromTriplets(t.begin(), t.end());
  coarse_->ldlt.compute(m);
  coarse_->rhs.resize(3 * A.rows());
  coarse_->sol.resize(3 * A.rows());
}

void LatticeMultigrid::smooth(Level& l) {
  // x += w D^-1 (b - A x).
  const std::int32_t n = l.matrix->rows();
  l.matrix->multiply(l.x.data(), l.r.data());
#pragma omp parallel for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    const double* d = l.inverse_diagonal.data() + 9 * std::size_t(i);
    const std::size_t o = 3 * std::size_t(i);
    const double r0 = l.b[o] - l.r[o], r1 = l.b[o + 1] - l.r[o + 1], r2 = l.b[o + 2] - l.r[o + 2];
    l.x[o] += l.damping * (d[0] * r0 + d[1] * r1 + d[2] * r2);
    l.x[o + 1] += l.damping * (d[3] * r0 + d[4] * r1 + d[5] * r2);
    l.x[o + 2] += l.damping * (d[6] * r0 + d[7] * r1 + d[8] * r2);
  }
}

void LatticeMultigrid::cycle(std::size_t level) {
  Level& l = levels_[level];
  if (level + 1 == levels_.size()) {
    coarse_->rhs = Eigen::Map<const Eigen::VectorXd>(l.b.data(), Eigen::Index(l.b.size()));
    coarse_->sol = coarse_->ldlt.solve(coarse_->rhs);
    std::copy_n(coarse_->sol.data(), l.x.size(), l.x.data());
    return;
  }
  std::fill(l.x.begin(), l.x.end(), 0.0);
  for (int s = 0; s < kSweeps; ++s) smooth(l);
  // Restrict the residual, correct from the coarser level, smooth again.
  l.matrix->multiply(l.x.data(), l.r.data());
  Level& c = levels_[level + 1];
  const std::int32_t nc = c.matrix->rows();
#pragma omp parallel for schedule(static)
  for (std::int32_t I = 0; I < nc; ++I) {
    double s[3] = {0.0, 0.0, 0.0};
    for (std::int64_t e = l.restrict_start[std::size_t(I)];
         e < l.restrict_start[std::size_t(I) + 1]; ++e) {
      const auto [i, w] = l.restrict_from[std::size_t(e)];
      for (int d = 0; d < 3; ++d)
        s[d] += w * (l.b[3 * std::size_t(i) + d] - l.r[3 * std::size_t(i) + d]);
    }
    for (int d = 0; d < 3; ++d) c.b[3 * std::size_t(I) + d] = s[d];
  }
  cycle(level + 1);
  const std::int32_t n = l.matrix->rows();
#pragma omp parallel for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    const Weights& w = l.prolong[std::size_t(i)];
    for (int e = 0; e < w.count; ++e)
      for (int d = 0; d < 3; ++d)
        l.x[3 * std::size_t(i) + d] +=
            w.weight[std::size_t(e)] * c.x[3 * std::size_t(w.node[std::size_t(e)]) + d];
  }
  for (int s = 0; s < kSweeps; ++s) smooth(l);
}

void LatticeMultigrid::apply(const double* r, double* z) {
  Level& f = levels_[0];
  std::copy_n(r, f.b.size(), f.b.data());
  cycle(0);
  std::copy_n(f.x.data(), f.x.size(), z);
}

}  // namespace sulci
