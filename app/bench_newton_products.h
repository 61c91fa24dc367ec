#pragma once
/// @file bench_newton_products.h
/// sulci_bench --newton-products: the Newton minimizer's building blocks
/// (assembly, the Hessian-vector product assembled and matrix-free, the
/// multigrid V-cycle) per tetrahedron, beside the force passes.

namespace sulci_bench {

/// Prints the table for an nx x ny x nz layer at lambda 0.54 roughened by
/// 0.05 a, 1 and 2 threads, medians of `repeats`. Returns the exit status.
int bench_newton_products(int nx, int ny, int nz, int repeats);

}  // namespace sulci_bench
