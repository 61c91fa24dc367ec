#pragma once
/// @file homogeneous_state.h
/// The unsulcified reference state: a layer laterally stretched by lambda_x,
/// lambda_y whose vertical stretch makes sigma_zz = 0 at the free surface.

#include "sim/core/neo_hookean.h"

namespace sulci {

/// Vertical stretch lambda_z with sigma_zz(lambda_x, lambda_y, lambda_z) = 0.
/// Solved by bracketed bisection on log(lambda_z); sigma_zz grows
/// monotonically with lambda_z, so the root is unique.
double vertical_stretch(const NeoHookean& material, double lambda_x, double lambda_y);

/// Energy density of the homogeneous state diag(lambda_x, lambda_y, lambda_z).
double homogeneous_energy_density(const NeoHookean& material, double lambda_x, double lambda_y);

/// The homogeneous state's largest compressive principal Cauchy stress
/// (positive = compression; 0 where neither lateral direction is compressed).
double homogeneous_compressive_stress(const NeoHookean& material, double lambda_x, double lambda_y);

}  // namespace sulci
