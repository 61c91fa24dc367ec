#include "sim/dynamics/block_sparse_matrix.h"

#include <algorithm>
#include <stdexcept>

namespace sulci {

void BlockSparseMatrix::set_pattern(const std::vector<std::vector<std::int32_t>>& columns) {
  std::vector<std::int64_t> start(columns.size() + 1, 0);
  for (std::size_t i = 0; i < columns.size(); ++i)
    start[i + 1] = start[i] + std::int64_t(columns[i].size());
  std::vector<std::int32_t> col(std::size_t(start.back()));
  for (std::size_t i = 0; i < columns.size(); ++i)
    std::copy(columns[i].begin(), columns[i].end(), col.begin() + start[i]);
  set_pattern(std::move(start), std::move(col));
}

void BlockSparseMatrix::set_pattern(std::vector<std::int64_t> row_start,
                                    std::vector<std::int32_t> column) {
  row_start_ = std::move(row_start);
  column_ = std::move(column);
  diagonal_.assign(std::size_t(rows()), -1);
  for (std::int32_t i = 0; i < rows(); ++i)
    for (std::int64_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
      if (column_[std::size_t(k)] == i) diagonal_[std::size_t(i)] = k;
  for (const std::int64_t d : diagonal_)
    if (d < 0) throw std::logic_error("block pattern without a diagonal block");
  values_.assign(9 * column_.size(), 0.0);
}

std::int64_t BlockSparseMatrix::block_index(std::int32_t i, std::int32_t j) const {
  const auto begin = column_.begin() + row_start_[std::size_t(i)];
  const auto end = column_.begin() + row_start_[std::size_t(i) + 1];
  const auto it = std::lower_bound(begin, end, j);
  if (it == end || *it != j) throw std::logic_error("block outside the pattern");
  return it - column_.begin();
}

void BlockSparseMatrix::set_zero() {
  std::fill(values_.begin(), values_.end(), 0.0);
}

void BlockSparseMatrix::multiply(const double* x, double* y) const {
  const std::int32_t n = rows();
#pragma omp parallel for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (std::int64_t k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      const double* b = values_.data() + 9 * k;
      const double* xj = x + 3 * std::size_t(column_[std::size_t(k)]);
      s0 += b[0] * xj[0] + b[1] * xj[1] + b[2] * xj[2];
      s1 += b[3] * xj[0] + b[4] * xj[1] + b[5] * xj[2];
      s2 += b[6] * xj[0] + b[7] * xj[1] + b[8] * xj[2];
    }
    y[3 * std::size_t(i)] = s0;
    y[3 * std::size_t(i) + 1] = s1;
    y[3 * std::size_t(i) + 2] = s2;
  }
}

double ordered_dot(const double* a, const double* b, std::int64_t n) {
  constexpr std::int64_t kBlock = 4096;
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> partial(std::size_t(std::max<std::int64_t>(blocks, 0)), 0.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < blocks; ++k) {
    double s = 0.0;
    for (std::int64_t i = k * kBlock; i < std::min(n, (k + 1) * kBlock); ++i) s += a[i] * b[i];
    partial[std::size_t(k)] = s;
  }
  double total = 0.0;
  for (const double p : partial) total += p;
  return total;
}

}  // namespace sulci
