#include "sim/mesh/tet_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <map>
#include <set>

#include "tests/sim/mesh_checks.h"

namespace sulci {
namespace {

using NodeSet = std::array<int, 4>;

NodeSet sorted_nodes(std::array<int, 4> n) {
  std::sort(n.begin(), n.end());
  return n;
}

std::set<NodeSet> tet_node_sets(const TetMesh& m) {
  std::set<NodeSet> s;
  for (const Tet& t : m.tets) s.insert(sorted_nodes({t.node[0], t.node[1], t.node[2], t.node[3]}));
  return s;
}

TEST(TetMesh, CountsVolumesAndBoxMatchTheLattice) {
  const TetMesh m = build_rect_lattice(8, 6, 4, 0.5);
  EXPECT_EQ(m.num_nodes(), 8 * 6 * 4);
  EXPECT_EQ(m.tets.size(), 5u * 8 * 6 * 3);
  EXPECT_EQ(m.shapes.size(), 10u);
  EXPECT_EQ(m.surface.size(), 2u * 8 * 6);
  EXPECT_DOUBLE_EQ(m.box_x, 4.0);
  EXPECT_DOUBLE_EQ(m.box_y, 3.0);
  double volume = 0.0;
  for (const Tet& t : m.tets) {
    const double v = m.shapes[t.shape].determinant() / 6.0;
    ASSERT_GT(v, 0.0);
    volume += v;
  }
  EXPECT_NEAR(volume, 8 * 6 * 3 * 0.125, 1e-12);
}

TEST(TetMesh, ElementShapesMatchTheirUnwrappedVertexPositions) {
  const TetMesh m = build_rect_lattice(6, 4, 3, 1.0);
  for (const Tet& t : m.tets) {
    Eigen::Matrix3d ds;
    Eigen::Vector3d p0 =
        Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * t.node[0]]) + image_offset(m, t.image, 0);
    for (int v = 1; v < 4; ++v)
      ds.col(v - 1) = Eigen::Map<const Eigen::Vector3d>(&m.rest[3 * t.node[v]]) +
                      image_offset(m, t.image, v) - p0;
    EXPECT_LT((ds - m.shapes[t.shape]).norm(), 1e-12);
  }
}

TEST(TetMesh, FacesAreSharedByTwoTetsExceptTopAndBottom) {
  testing::expect_faces_shared_except_top_and_bottom(build_rect_lattice(6, 4, 4, 1.0));
}

TEST(TetMesh, BatchesOfOneColourShareNoNode) {
  const TetMesh m = build_rect_lattice(6, 4, 4, 1.0);
  ASSERT_EQ(m.num_colors(), 8);
  EXPECT_EQ(m.color_start.back(), m.num_batches());
  for (int c = 0; c < m.num_colors(); ++c) {
    std::set<int> seen;
    for (int b = m.color_start[c]; b < m.color_start[c + 1]; ++b) {
      std::set<int> mine;
      for (int t = m.batch_start[b]; t < m.batch_start[b + 1]; ++t)
        for (int n : m.tets[t].node) mine.insert(n);
      for (int n : mine) EXPECT_TRUE(seen.insert(n).second) << "colour " << c << " node " << n;
    }
  }
}

// The split is reflected between neighbouring cubes, so mirroring the
// lattice in x, y or z maps the set of tetrahedra onto itself.
TEST(TetMesh, MeshIsSymmetricUnderReflectionsInXYZ) {
  const int nx = 6, ny = 8, nz = 5;  // nz odd: the mid-plane is a node plane
  const TetMesh m = build_rect_lattice(nx, ny, nz, 1.0);
  const auto original = tet_node_sets(m);
  auto reflect = [&](int axis) {
    std::set<NodeSet> out;
    for (const Tet& t : m.tets) {
      std::array<int, 4> n{};
      for (int v = 0; v < 4; ++v) {
        int i = t.node[v] % nx, j = (t.node[v] / nx) % ny, k = t.node[v] / (nx * ny);
        if (axis == 0) i = (nx - i) % nx;
        if (axis == 1) j = (ny - j) % ny;
        if (axis == 2) k = nz - 1 - k;
        n[v] = m.node_index(i, j, k);
      }
      out.insert(sorted_nodes(n));
    }
    return out;
  };
  for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(reflect(axis), original) << "axis " << axis;
  // A shift by one cell is not a symmetry (it swaps the two split types)...
  std::set<NodeSet> shifted;
  for (const Tet& t : m.tets) {
    std::array<int, 4> n{};
    for (int v = 0; v < 4; ++v) {
      const int i = t.node[v] % nx, rest = t.node[v] - i;
      n[v] = rest + (i + 1) % nx;
    }
    shifted.insert(sorted_nodes(n));
  }
  EXPECT_NE(shifted, original);
}

TEST(TetMesh, SurfaceTrianglesTileTheTopFaceCounterClockwise) {
  testing::expect_surface_tiles_top_counter_clockwise(build_rect_lattice(4, 6, 3, 1.0));
}

TEST(TetMesh, OddOrTinyLateralCountsAreRefusedWithTheReason) {
  try {
    build_rect_lattice(7, 8, 3, 1.0);
    FAIL() << "odd nx accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos);
  }
  EXPECT_THROW(build_rect_lattice(8, 8, 1, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sulci
