#pragma once
/// @file bench_hessian_spectrum.h
/// sulci_bench --hessian-spectrum: whether a saved state is a minimum. A
/// small residual does not say so (a saddle has none either); the lowest
/// eigenvalues of the exact Hessian do. Lanczos with full
/// reorthogonalisation on the assembled Hessian over the free nodes, for
/// the whole energy and for its elastic part alone.

#include <string>

namespace sulci_bench {

/// Prints the lowest Ritz values of `steps` Lanczos steps (each an upper
/// bound on an eigenvalue: a negative one proves the state is no minimum)
/// and the highest. Returns the exit status.
int bench_hessian_spectrum(const std::string& state, int steps);

}  // namespace sulci_bench
