#pragma once
/// @file surface_snapshot.h
/// A plain copy of the free surface for drawing and analysis: an
/// (nx+1) x (ny+1) grid of unwrapped vertices (the seam column and row repeat
/// the first ones shifted by the box), its triangles, and scalar fields.
/// It holds no reference to the simulation, so it can cross threads.

#include <cstdint>
#include <string>
#include <vector>

namespace sulci {

/// Scalar fields a surface can be coloured by.
enum class SurfaceField {
  kCompressiveStress,  ///< largest compressive principal Cauchy stress (positive = compression)
  kHeight,             ///< z minus the mean surface height
  kEnergyDensity,      ///< neo-Hookean energy density of the adjacent elements
  kContact,            ///< 1 where the node is in self-contact
};

/// Parse "stress", "height", "energy" or "contact"; false if unknown.
bool parse_surface_field(const std::string& name, SurfaceField* field);
/// The command-line name of a field.
const char* surface_field_name(SurfaceField field);
/// A label with units for colour bars.
const char* surface_field_label(SurfaceField field);

/// The block's cut, as in the paper's Fig. 1: the layer's four periodic side
/// faces (the lattice's boundary column and row at x = 0 and y = 0, and the
/// same nodes again at x = box_x and y = box_y, unwrapped) and its base, one
/// triangle mesh with vertices of its own so each face keeps its edges.
struct SideFaces {
  std::vector<float> position;           ///< xyz per vertex
  std::vector<std::uint32_t> triangles;  ///< three vertex indices each
  /// Per vertex, one array per SurfaceField where the field is defined in the
  /// volume (stress and energy density: the mean over the elements at the
  /// node; height: z minus the mean surface height). Self-contact is a
  /// property of the free surface only: its array is empty.
  std::vector<float> field[4];
  bool empty() const { return triangles.empty(); }
  std::size_t vertex_count() const { return position.size() / 3; }
};

struct SurfaceSnapshot {
  int nx = 0, ny = 0;  ///< lattice nodes; the grid has (nx+1) x (ny+1) vertices
  float box_x = 0, box_y = 0;
  std::vector<float> position;  ///< xyz per grid vertex
  std::vector<std::uint32_t>
      triangles;  ///< three grid-vertex indices each, counter-clockwise from above
  /// Per grid vertex, one array per SurfaceField (indexed by its value).
  std::vector<float> field[4];
  float mean_height = 0;  ///< also the deformed thickness: the base sits at z = 0
  SideFaces sides;        ///< empty where the snapshot has none (synthetic surfaces)
  // Figures of the state, for overlays.
  std::int64_t step = 0;
  double lambda_x = 1, lambda_y = 1;
  double energy_ratio = 1;         ///< U / U_ref
  int sulci_I = -1, sulci_Y = -1;  ///< sulcus counts (-1: not counted)
  /// The homogeneous state's values at this stretch (0: unknown), which a
  /// colour range with a physical meaning is built from: its largest
  /// compressive stress and its energy density.
  float flat_stress = 0, flat_energy_density = 0;

  int grid_index(int i, int j) const { return j * (nx + 1) + i; }
  std::size_t vertex_count() const { return position.size() / 3; }
};

}  // namespace sulci
