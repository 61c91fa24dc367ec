#pragma once
/// @file vtu_export.h
/// A state as a VTK unstructured grid (.vtu) for ParaView: current
/// positions, displacement and the self-contact flag per point; J, energy
/// density and the Cauchy stress per tetrahedron. Elements that straddle
/// the periodic seam get their own copies of the wrapped nodes, so every
/// element is drawn with its true shape.
///
/// By default the arrays are binary: appended raw data, each array
/// zlib-compressed in blocks with UInt64 headers (VTK XML file version 1.0,
/// read by ParaView 5 and VTK >= 6). ASCII stays available for people and
/// scripts that read the numbers as text.

#include <string>

namespace sulci {

class Simulation;

/// How a .vtu file stores its arrays.
enum class VtuFormat {
  kBinary,         ///< appended raw data, zlib-compressed, doubles (the default)
  kBinaryFloat32,  ///< the same with the real numbers rounded to Float32 (half the size)
  kAscii,          ///< every number as text inside its DataArray
};

/// The .vtu file's bytes for the simulation's current state.
std::string vtu_text(const Simulation& sim, VtuFormat format = VtuFormat::kBinary);

/// Write it atomically (throws OutputError; an old file stays whole).
void write_vtu(const std::string& path, const Simulation& sim,
               VtuFormat format = VtuFormat::kBinary);

/// The start every .vtu file this program writes has, for check_replaceable.
inline constexpr const char* kVtuSignature = "<?xml version=\"1.0\"?>\n<VTKFile";

}  // namespace sulci
