#pragma once
/// @file surface_analysis.h
/// Figures of a sulcified surface beside the sulcus counts: the pattern's
/// dominant spacing (Fourier transform of the surface height), a surface
/// profile along a line (Fig. 2a, b), the depth-averaged energy density in
/// material coordinates (Fig. 3a, b) and the energy density against depth
/// (Fig. 3c).

#include <vector>

namespace sulci {

class Simulation;

/// The dominant spacing of a periodic height field h (nx x ny, index
/// j * nx + i, on a box box_x x box_y): the wavelength at the peak of the
/// radially averaged power spectrum (bins 2 pi / box_x wide), refined by
/// the power-weighted mean over the peak bin and its neighbours. Returns 0
/// for a flat field.
double dominant_wavelength(const std::vector<double>& h, int nx, int ny, double box_x,
                           double box_y);

/// The dominant spacing of the simulation's top surface in units of h.
double dominant_spacing(const Simulation& sim);

/// How the height field's variation is oriented: the power-weighted mean of
/// (q_x^2 - q_y^2) / |q|^2 over its spectrum. +1 when the height varies only
/// along x (stripes, the sulci, run along y, perpendicular to x), -1 when
/// only along y, 0 for an isotropic pattern or a flat field.
double wavevector_anisotropy(const std::vector<double>& h, int nx, int ny, double box_x,
                             double box_y);

/// wavevector_anisotropy of the simulation's top surface.
double surface_anisotropy(const Simulation& sim);

/// One point of a surface profile: where a top node of the row is now.
struct ProfilePoint {
  double x, z;
};

/// The top surface's row of nodes nearest the reference line y = y_ref,
/// in the order of x (sulci fold the surface, so x need not increase).
std::vector<ProfilePoint> surface_profile(const Simulation& sim, double y_ref);

/// Energy density averaged through the thickness of each reference column
/// cell (i, j), index j * nx + i, in units of mu: the map of Fig. 3a, b.
std::vector<double> column_energy_map(const Simulation& sim);

/// Energy density averaged over each layer of elements, bottom (k = 0) to
/// top, in units of mu: Fig. 3c. Depth of layer k is (nz - 1.5 - k) a.
std::vector<double> layer_energy_profile(const Simulation& sim);

}  // namespace sulci
