#pragma once
/// @file vtu_export.h
/// A state as a VTK unstructured grid (.vtu, ASCII) for ParaView: current
/// positions, displacement and the self-contact flag per point; J, energy
/// density and the Cauchy stress per tetrahedron. Elements that straddle
/// the periodic seam get their own copies of the wrapped nodes, so every
/// element is drawn with its true shape.

#include <string>

namespace sulci {

class Simulation;

/// The .vtu file's text for the simulation's current state.
std::string vtu_text(const Simulation& sim);

/// Write it atomically (throws OutputError; an old file stays whole).
void write_vtu(const std::string& path, const Simulation& sim);

}  // namespace sulci
