#include "sim/dynamics/newton_minimizer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/contact/contact_hessian.h"
#include "sim/contact/surface_intersections.h"
#include "sim/elastic/element_hessian.h"
#include "sim/mesh/batch_slabs.h"

namespace sulci {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Add a 3 x 3 block of a 12 x 12 (column-major Eigen) into a row-major block.
template <class M>
void add_block(double* out, const M& h, int a, int b) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] += h(3 * a + r, 3 * b + c);
}

}  // namespace

NewtonMinimizer::NewtonMinimizer(const TetMesh& mesh)
    : mesh_(mesh), multigrid_(std::make_unique<LatticeMultigrid>(mesh.nx, mesh.ny, mesh.nz)) {
  // The elements' pattern: free nodes that share a tetrahedron.
  const std::int32_t first = mesh.first_free_node();
  element_columns_.assign(std::size_t(mesh.num_nodes() - first), {});
  for (const Tet& t : mesh.tets)
    for (const std::int32_t a : t.node)
      for (const std::int32_t b : t.node)
        if (a >= first && b >= first) element_columns_[std::size_t(a - first)].push_back(b - first);
  for (std::int32_t n = 0; n < std::int32_t(element_columns_.size()); ++n) {
    std::vector<std::int32_t>& c = element_columns_[std::size_t(n)];
    c.push_back(n);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  slabs_ = batch_slabs(mesh);
}

NewtonMinimizer::~NewtonMinimizer() = default;

void NewtonMinimizer::evaluate(const EnergyTerms& terms, const double* x, Evaluation& out) {
  out.force.assign(3 * std::size_t(mesh_.num_nodes()), 0.0);
  ElasticTally tally;
  const ElasticParams params{terms.material, 0.0};
  out.inverted = add_elastic_forces(mesh_, *terms.shapes, params, x, nullptr, out.force.data(),
                                    &tally, &batch_energy_);
  out.energy = tally.energy;
  if (terms.contact) {
    ContactTally contact;
    terms.contact->add_forces(x, out.force.data(), &contact);
    out.energy += contact.energy;
  }
  if (terms.mold) out.energy += terms.mold->add_forces(x, out.force.data());
  double worst2 = 0.0;
  for (std::size_t n = 3 * std::size_t(mesh_.first_free_node()); n < out.force.size(); n += 3)
    worst2 = std::max(worst2, out.force[n] * out.force[n] + out.force[n + 1] * out.force[n + 1] +
                                  out.force[n + 2] * out.force[n + 2]);
  out.residual = std::sqrt(worst2);
}

void NewtonMinimizer::build_pattern(const std::vector<ContactModel::PairInRange>& pairs) {
  // The elements' columns, with those that contact pairs join.
  const std::int32_t first = mesh_.first_free_node();
  std::vector<std::pair<std::int32_t, std::int32_t>> extra;
  for (const ContactModel::PairInRange& p : pairs)
    for (const std::int32_t a : p.node)
      for (const std::int32_t b : p.node) extra.emplace_back(a - first, b - first);
  std::sort(extra.begin(), extra.end());
  extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
  const std::size_t rows = element_columns_.size();
  std::vector<std::int64_t> start(rows + 1, 0);
  std::vector<std::int32_t> column;
  column.reserve(rows * 16 + extra.size());
  std::size_t e = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const std::vector<std::int32_t>& base = element_columns_[i];
    std::size_t b = 0;
    for (; e < extra.size() && std::size_t(extra[e].first) == i; ++e) {
      for (; b < base.size() && base[b] < extra[e].second; ++b) column.push_back(base[b]);
      if (b < base.size() && base[b] == extra[e].second) ++b;
      column.push_back(extra[e].second);
    }
    column.insert(column.end(), base.begin() + std::ptrdiff_t(b), base.end());
    start[i + 1] = std::int64_t(column.size());
  }
  // The projected matrix takes the pattern only when it is needed.
  exact_.set_pattern(start, column);
  surrogate_.set_pattern(std::move(start), std::move(column));
}

void NewtonMinimizer::assemble(const EnergyTerms& terms, const double* x, double entering_margin) {
  pairs_.clear();
  entering_.clear();
  if (terms.contact) {
    terms.contact->pairs_in_range(x, pairs_);
    const ContactParams& p = terms.contact->params();
    const double margin = std::min(entering_margin, p.near_skin);
    if (margin > 0.0) terms.contact->pairs_entering(x, p.range + margin, entering_);
  }
  std::vector<ContactModel::PairInRange> all;
  all.reserve(pairs_.size() + entering_.size());
  all.insert(all.end(), pairs_.begin(), pairs_.end());
  all.insert(all.end(), entering_.begin(), entering_.end());
  build_pattern(all);
  fill(terms, x, false);
  multigrid_->setup(surrogate_);
  projected_ready_ = false;
}

void NewtonMinimizer::assemble_projected(const EnergyTerms& terms, const double* x) {
  if (projected_ready_) return;
  projected_.set_pattern(exact_.row_start(), exact_.column());
  fill(terms, x, true);
  projected_ready_ = true;
}

void NewtonMinimizer::fill(const EnergyTerms& terms, const double* x, bool projected) {
  // The exact Hessian with the preconditioner's PSD surrogate, or the
  // projected Hessian alone (eigen-decompositions: made only when needed).
  const std::int32_t first = mesh_.first_free_node();
  BlockSparseMatrix& one = projected ? projected_ : exact_;
  BlockSparseMatrix* two = projected ? nullptr : &surrogate_;
  // Elements slab by slab (batch_slabs.h): each row receives its blocks in
  // the same order on any thread count, and each slab writes its own rows
  // in order (colour by colour, every colour would sweep the whole matrix).
  for_each_tet_by_slab(mesh_, slabs_, [&](const Tet& tet) {
    Eigen::Matrix<double, 12, 12> h, h2;
    tet_hessians(edge_matrix(mesh_, tet, x), terms.shapes->dm_inv[tet.shape],
                 terms.shapes->volume[tet.shape], terms.material, projected ? nullptr : &h,
                 projected ? &h : nullptr, projected ? nullptr : &h2);
    // Both matrices share the pattern: one lookup serves them.
    for (int va = 0; va < 4; ++va) {
      if (tet.node[std::size_t(va)] < first) continue;
      for (int vb = 0; vb < 4; ++vb)
        if (tet.node[std::size_t(vb)] >= first) {
          const std::int64_t k =
              one.block_index(tet.node[std::size_t(va)] - first, tet.node[std::size_t(vb)] - first);
          add_block(one.value(k), h, va, vb);
          if (two) add_block(two->value(k), h2, va, vb);
        }
    }
  });
  // Contact pairs: their blocks in parallel, added in pair order.
  if (!pairs_.empty()) {
    std::vector<Eigen::Matrix<double, 12, 12>> blocks(pairs_.size()), second(pairs_.size());
    const ContactParams params = terms.contact->params();
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t p = 0; p < pairs_.size(); ++p) {
      const PairHessian h =
          pair_hessian(pairs_[p].vertex_triangle, pairs_[p].corner, params, projected);
      blocks[p] = h.hessian;
      second[p] = h.gauss_newton;
    }
    for (std::size_t p = 0; p < pairs_.size(); ++p)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          const std::int32_t i = pairs_[p].node[a] - first, j = pairs_[p].node[b] - first;
          add_block(one.block(i, j), blocks[p], a, b);
          if (two) add_block(two->block(i, j), second[p], a, b);
        }
  }
  // Pairs just past the range carry the curvature they would have in it:
  // without it the model misses the pairs a step brings into range (the
  // penalty's second derivative jumps from 0 to 2 K a^3 / d_c^2 there).
  if (!entering_.empty()) {
    std::vector<Eigen::Matrix<double, 12, 12>> blocks(entering_.size());
    const ContactParams params = terms.contact->params();
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t p = 0; p < entering_.size(); ++p)
      blocks[p] = pair_entering_block(entering_[p].vertex_triangle, entering_[p].corner, params);
    for (std::size_t p = 0; p < entering_.size(); ++p)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          const std::int32_t i = entering_[p].node[a] - first, j = entering_[p].node[b] - first;
          add_block(one.block(i, j), blocks[p], a, b);
          if (two) add_block(two->block(i, j), blocks[p], a, b);
        }
  }
  // The mold's Gauss-Newton blocks serve every matrix.
  if (terms.mold) {
    terms.mold->hessian_blocks(x, mold_blocks_);
    const std::int32_t s0 = mesh_.first_surface_node();
    for (std::int32_t n = s0; n < mesh_.num_nodes(); ++n)
      for (BlockSparseMatrix* h : {&one, two}) {
        if (!h) continue;
        double* d = h->block(n - first, n - first);
        for (int m = 0; m < 9; ++m) d[m] += mold_blocks_[9 * std::size_t(n - s0) + std::size_t(m)];
      }
  }
}

NewtonMinimizer::Solve NewtonMinimizer::solve(bool projected, const double* rhs, double* s,
                                              double rel_tol, int max_iterations) {
  const BlockSparseMatrix& H = projected ? projected_ : exact_;
  const std::int64_t n = 3 * std::int64_t(H.rows());
  Solve out;
  r_.assign(rhs, rhs + n);
  z_.resize(std::size_t(n));
  p_.resize(std::size_t(n));
  q_.resize(std::size_t(n));
  std::fill(s, s + n, 0.0);
  const double target2 = rel_tol * rel_tol * ordered_dot(rhs, rhs, n);
  if (!(target2 > 0.0)) return out;
  multigrid_->apply(r_.data(), z_.data());
  p_ = z_;
  double rz = ordered_dot(r_.data(), z_.data(), n);
  int& it = out.iterations;
  while (it < max_iterations) {
    H.multiply(p_.data(), q_.data());
    const double pq = ordered_dot(p_.data(), q_.data(), n);
    if (!(pq > 0.0)) {
      out.negative_curvature = true;
      break;
    }
    const double alpha = rz / pq;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      s[i] += alpha * p_[std::size_t(i)];
      r_[std::size_t(i)] -= alpha * q_[std::size_t(i)];
    }
    ++it;
    if (ordered_dot(r_.data(), r_.data(), n) <= target2) break;
    multigrid_->apply(r_.data(), z_.data());
    const double rz_next = ordered_dot(r_.data(), z_.data(), n);
    const double beta = rz_next / rz;
    rz = rz_next;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      p_[std::size_t(i)] = z_[std::size_t(i)] + beta * p_[std::size_t(i)];
  }
  return out;
}

void NewtonMinimizer::add_negative_curvature(const double* f, double* step, std::int64_t n) const {
  // CG stopped at p_ with p^T H p <= 0: along it, oriented downhill, the
  // quadratic model falls without bound, and the truncated step leaves it
  // out. Sized kNegativeCurvatureScale times the step (40 iterations from
  // the default state at step 6000: 20 % more descent than without; from a
  // refined h = 24 a state with one negative eigenvalue: 35 %; README).
  const double ss = ordered_dot(step, step, n), pp = ordered_dot(p_.data(), p_.data(), n);
  if (!(ss > 0.0 && pp > 0.0 && negative_curvature_scale_ > 0.0)) return;
  double scale = negative_curvature_scale_ * std::sqrt(ss / pp);
  if (ordered_dot(f, p_.data(), n) < 0.0) scale = -scale;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) step[i] += scale * p_[std::size_t(i)];
}

NewtonReport NewtonMinimizer::iterate(const EnergyTerms& terms, std::vector<double>& x) {
  NewtonReport report;
  const std::size_t free0 = 3 * std::size_t(mesh_.first_free_node());
  const std::int64_t n = std::int64_t(x.size() - free0);
  Evaluation now;
  evaluate(terms, x.data(), now);
  report.energy_before = report.energy = now.energy;
  report.residual_before = report.residual = now.residual;
  if (!(now.residual > 0.0) || now.inverted > 0) return report;
  const double* f = now.force.data() + free0;
  const double f2 = ordered_dot(f, f, n);
  const std::int64_t crossings = terms.contact ? count_surface_intersections(mesh_, x.data()) : 0;
  auto t0 = std::chrono::steady_clock::now();
  // No entering pairs (assemble()'s margin): with the margin at the depth
  // where one pair's force matches the largest nodal force, the 24 x 24 x 7
  // sulcified test layer took 157 iterations to 1e-8 instead of 97, and on
  // the default state at step 6000 halved the iterations per second for
  // twice the energy drop per iteration (README, "Minimisers side by side").
  assemble(terms, x.data());
  report.assemble_seconds = seconds_since(t0);
  // Inexact Newton: the linear solve's tolerance shrinks with the force,
  // so convergence is quadratic near the minimum (forcing term ~ |f|).
  const double unit = terms.material.mu * mesh_.a * mesh_.a;
  const double forcing = std::min(0.1, std::sqrt(f2) / unit);
  std::vector<double> step(static_cast<std::size_t>(n)), trial(x.size());
  Evaluation at;
  for (int shift = 0; shift < 4; ++shift) {
    const bool projected = shift > 0;
    if (projected) assemble_projected(terms, x.data());
    if (shift > 0) {
      // The direction failed: lean towards steepest descent by adding a
      // multiple of the diagonal to the projected matrix, growing each time.
      const double factor = std::pow(10.0, 2 * shift - 4);
      for (std::int32_t i = 0; i < projected_.rows(); ++i) {
        double* d = projected_.block(i, i);
        const double trace = d[0] + d[4] + d[8];
        for (int k = 0; k < 3; ++k) d[4 * k] += factor * trace / 3.0;
      }
      report.shifts = shift;
    }
    t0 = std::chrono::steady_clock::now();
    Solve solved = solve(projected, f, step.data(), forcing, kMaxCgIterations);
    report.cg_iterations += solved.iterations;
    if (!projected && solved.negative_curvature && solved.iterations == 0) {
      // Negative curvature at once: no exact-Hessian direction; the projected one.
      report.projected = true;
      assemble_projected(terms, x.data());
      solved = solve(true, f, step.data(), forcing, kMaxCgIterations);
      report.cg_iterations += solved.iterations;
    }
    report.truncated = report.truncated || solved.negative_curvature;
    if (solved.negative_curvature && !projected && !report.projected)
      add_negative_curvature(f, step.data(), n);
    report.solve_seconds += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    // No node moves by more than a lattice spacing in one iteration.
    double largest2 = 0.0;
    for (std::int64_t i = 0; i < n; i += 3)
      largest2 = std::max(largest2, step[std::size_t(i)] * step[std::size_t(i)] +
                                        step[std::size_t(i) + 1] * step[std::size_t(i) + 1] +
                                        step[std::size_t(i) + 2] * step[std::size_t(i) + 2]);
    double alpha = std::min(1.0, kMaxMove * mesh_.a / std::max(std::sqrt(largest2), 1e-300));
    const double slope = ordered_dot(f, step.data(), n);  // -dE/dalpha at 0
    if (!(slope > 0.0)) continue;
    for (int h = 0; h <= kMaxHalvings; ++h, alpha *= 0.5) {
      ++report.line_search_trials;
      std::copy(x.begin(), x.end(), trial.begin());
      for (std::int64_t i = 0; i < n; ++i)
        trial[free0 + std::size_t(i)] += alpha * step[std::size_t(i)];
      evaluate(terms, trial.data(), at);
      if (at.inverted > 0 || !std::isfinite(at.energy)) continue;
      // Armijo on the energy; once the decrease is below the energy's own
      // rounding, a smaller force decides instead.
      const double noise = 1e-13 * std::abs(now.energy);
      const bool armijo = at.energy <= now.energy - 1e-4 * alpha * slope;
      const bool flat = std::abs(at.energy - now.energy) <= noise &&
                        ordered_dot(at.force.data() + free0, at.force.data() + free0, n) < f2;
      if (!armijo && !flat) continue;
      if (terms.contact && count_surface_intersections(mesh_, trial.data()) > crossings) continue;
      x.swap(trial);
      report.search_seconds += seconds_since(t0);
      report.step = alpha;
      report.energy = at.energy;
      report.residual = at.residual;
      return report;
    }
  }
  // No step found: the contact lists follow the trials; bring them back.
  evaluate(terms, x.data(), now);
  return report;
}

}  // namespace sulci
