#pragma once
/// @file block_sparse_matrix.h
/// A symmetric matrix of 3 x 3 blocks over nodes, stored by rows (each row's
/// columns sorted), and the vector operations the Newton minimizer's
/// conjugate gradients need. Every operation gives the same bits on any
/// thread count: rows are independent and sums are taken in fixed blocks
/// added in order.

#include <cstdint>
#include <vector>

namespace sulci {

class BlockSparseMatrix {
 public:
  /// Rows and columns 0 .. n-1; `columns[i]` lists row i's columns
  /// (sorted, unique, including i). Values are set to zero.
  void set_pattern(const std::vector<std::vector<std::int32_t>>& columns);
  /// The same, from a row-start array (size n + 1) and the columns.
  void set_pattern(std::vector<std::int64_t> row_start, std::vector<std::int32_t> column);

  std::int32_t rows() const { return std::int32_t(row_start_.size()) - 1; }
  std::int64_t blocks() const { return std::int64_t(column_.size()); }
  const std::vector<std::int64_t>& row_start() const { return row_start_; }
  const std::vector<std::int32_t>& column() const { return column_; }
  /// Block k (9 values, row-major) in row order.
  double* value(std::int64_t k) { return values_.data() + 9 * k; }
  const double* value(std::int64_t k) const { return values_.data() + 9 * k; }
  /// Block (i, j) (row-major); j must be in row i's pattern.
  double* block(std::int32_t i, std::int32_t j) { return value(block_index(i, j)); }
  /// The k of block (i, j) for value(k): matrices of one pattern share it.
  std::int64_t block_index(std::int32_t i, std::int32_t j) const;
  /// The diagonal block of row i.
  const double* diagonal(std::int32_t i) const { return value(diagonal_[std::size_t(i)]); }

  void set_zero();
  /// y = A x (vectors of 3 rows() values).
  void multiply(const double* x, double* y) const;

 private:
  std::vector<std::int64_t> row_start_{0};
  std::vector<std::int32_t> column_;
  std::vector<std::int64_t> diagonal_;
  std::vector<double> values_;
};

/// Sum of a[i] b[i], i < n, in fixed blocks added in order.
double ordered_dot(const double* a, const double* b, std::int64_t n);

}  // namespace sulci
