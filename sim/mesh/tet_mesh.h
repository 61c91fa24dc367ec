#pragma once
/// @file tet_mesh.h
/// The tetrahedral mesh of the layer before growth: nodes, elements that
/// refer to a small table of reference shapes, the periodic images of their
/// vertices, the surface triangles, and a colouring of element batches that
/// lets threads add forces without races and in a fixed order.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace sulci {

/// One tetrahedron. Vertex v sits at position(node[v]) + (image bit x) * box_x
/// + (image bit y) * box_y, so elements that straddle the periodic seam see
/// their true shape.
struct Tet {
  std::array<std::int32_t, 4> node;
  std::uint8_t shape;  ///< index into TetMesh::shapes
  std::uint8_t image;  ///< bit 2v: vertex v wraps in x; bit 2v+1: in y
};

/// A surface triangle of the top face, with the same image convention
/// (bit 2v for x, 2v+1 for y). Vertices run counter-clockwise seen from above.
struct SurfaceTriangle {
  std::array<std::int32_t, 3> node;
  std::uint8_t image;
};

/// The layer's mesh. Nodes are numbered n = (k * ny + j) * nx + i; the base
/// layer k = 0 is clamped, so the free nodes are [first_free_node, num_nodes).
struct TetMesh {
  int nx = 0, ny = 0, nz = 0;  ///< node counts; x and y periodic
  double a = 1.0;              ///< vertical lattice spacing; h = (nz - 1) a
  double dx = 1.0, dy = 1.0;   ///< in-plane spacing of columns and rows
  double box_x = 0.0, box_y = 0.0;
  double volume = 0.0;  ///< reference volume of the layer before growth

  std::vector<double> rest;  ///< reference positions, xyz interleaved
  std::vector<Tet> tets;
  /// Reference edge matrices [X1-X0, X2-X0, X3-X0] before growth, one per shape.
  std::vector<Eigen::Matrix3d> shapes;

  /// Elements are stored batch by batch (a batch is one cube or prism);
  /// batch b holds tets [batch_start[b], batch_start[b+1]).
  std::vector<std::int32_t> batch_start;
  /// Batches of one colour share no node; colour c holds batches
  /// [color_start[c], color_start[c+1]).
  std::vector<std::int32_t> color_start;

  std::vector<SurfaceTriangle> surface;  ///< triangles of the free top face

  int num_nodes() const { return nx * ny * nz; }
  int first_free_node() const { return nx * ny; }
  int first_surface_node() const { return nx * ny * (nz - 1); }
  int node_index(int i, int j, int k) const { return (k * ny + j) * nx + i; }
  int num_batches() const { return static_cast<int>(batch_start.size()) - 1; }
  int num_colors() const { return static_cast<int>(color_start.size()) - 1; }
};

/// Offset of an image code's vertex v: (bit x, bit y) times the box size.
inline Eigen::Vector3d image_offset(const TetMesh& m, std::uint8_t image, int v) {
  return {((image >> (2 * v)) & 1) ? m.box_x : 0.0, ((image >> (2 * v + 1)) & 1) ? m.box_y : 0.0,
          0.0};
}

/// Rectangular lattice of nx x ny x nz nodes, vertical spacing a, each box
/// split into five tetrahedra with the split reflected between neighbouring
/// boxes (supplement, "Mesh geometry"). The periodic box is box_x x box_y
/// (0: nx a x ny a, cubes), so a unit cell's side is independent of the node
/// count. nx and ny must be even and >= 4, nz >= 2; throws
/// std::invalid_argument otherwise.
TetMesh build_rect_lattice(int nx, int ny, int nz, double a, double box_x = 0.0,
                           double box_y = 0.0);

/// The supplement's alternative: nodes on a triangular lattice (rows offset
/// by half a column, row spacing sqrt(3)/2 of the column spacing by default),
/// each triangular prism split into three tetrahedra. The split follows the
/// three-colouring of the lattice's nodes, which every reflection across a
/// lattice line preserves, so neighbouring prisms are mirror images and
/// every shared face carries one diagonal; successive layers are mirrored in
/// z. nx must be a multiple of 3 and >= 6, ny even and >= 4, nz >= 2. The
/// box defaults to nx a x ny a sqrt(3)/2.
TetMesh build_hex_prism_lattice(int nx, int ny, int nz, double a, double box_x = 0.0,
                                double box_y = 0.0);

/// A mesh with its counts, spacing, box (both sides > 0) and volume set and
/// no nodes or elements yet: the common start of the lattice builders.
/// Throws std::invalid_argument for nz < 2 or a non-positive a or side.
TetMesh empty_layer_mesh(int nx, int ny, int nz, double a, double box_x, double box_y);

/// Index of a reference shape in m.shapes, added when new (shapes equal
/// to 1e-12 relative are one).
std::uint8_t intern_shape(TetMesh& m, const Eigen::Matrix3d& X);

}  // namespace sulci
