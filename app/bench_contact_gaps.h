#pragma once
/// @file bench_contact_gaps.h
/// sulci_bench --contact-gaps: how deep the pairs in range of a saved state
/// sit. The penalty K a^3 g^2, g = 1 - d / d_c, is only C1 at g = 0, where
/// its curvature jumps from 0 to 2 K a^3 / d_c^2; the share of pairs near
/// g = 0 says how much of the contact a Newton step meets that kink with.

#include <string>

namespace sulci_bench {

/// Prints the pairs in range at the state in `path` by half-decade of g,
/// by kind, and the share with g below 0.05. Returns the exit status.
int bench_contact_gaps(const std::string& path);

}  // namespace sulci_bench
