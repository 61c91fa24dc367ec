#include "sim/cube_kernel.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace sulci {

namespace {

constexpr int kLanes = 8;
constexpr int kChunk = 16;  ///< groups of eight cubes per gather-compute-scatter pass

// Eight lanes of floats: GCC's vector extension, one AVX register where the
// target has it, lowered to narrower or scalar code elsewhere.
typedef float v8f __attribute__((vector_size(4 * kLanes)));
typedef int v8i __attribute__((vector_size(4 * kLanes)));

// The five tetrahedra of eight cubes: forces added to force[corner][xyz];
// returns 1 per lane for each inverted element.
v8i tets_of_cubes(const int (*local)[4], const float (*dm_inv)[9], const float* volume, float mu, float K,
                  const v8f (*rel)[3], v8f (*force)[3]) {
  v8i bad = v8i{};
  const v8f zero = v8f{}, one = zero + 1.0f;
  for (int t = 0; t < 5; ++t) {
    const int* v = local[t];
    const float* D = dm_inv[t];
    // F = Ds Dm^-1, Ds's columns the edges from corner v[0].
    v8f F[3][3];
    for (int r = 0; r < 3; ++r) {
      const v8f e1 = rel[v[1]][r] - rel[v[0]][r], e2 = rel[v[2]][r] - rel[v[0]][r], e3 = rel[v[3]][r] - rel[v[0]][r];
      for (int k = 0; k < 3; ++k) F[r][k] = e1 * D[0 * 3 + k] + e2 * D[1 * 3 + k] + e3 * D[2 * 3 + k];
    }
    // Cofactor matrix J F^-T from the columns of F.
    v8f cof[3][3];
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      cof[0][k] = F[1][k1] * F[2][k2] - F[2][k1] * F[1][k2];
      cof[1][k] = F[2][k1] * F[0][k2] - F[0][k1] * F[2][k2];
      cof[2][k] = F[0][k1] * F[1][k2] - F[1][k1] * F[0][k2];
    }
    const v8f J = F[0][0] * cof[0][0] + F[1][0] * cof[1][0] + F[2][0] * cof[2][0];
    const v8i ok = J > zero;
    bad += ok + 1;  // ok is -1 where true, 0 where false
    const v8f Js = ok ? J : one;
    v8f I1 = zero;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) I1 += F[r][k] * F[r][k];
    // J^(-2/3): Newton for y = J^(-1/3) from y0 = 3 / (J + 2), which lies
    // below the root for every J > 0 (J y0^3 <= 1), so the steps rise
    // monotonically; six reach float precision for 0.05 < J < 20.
    v8f y = 3.0f / (Js + 2.0f);
    for (int it = 0; it < 6; ++it) y = y * (4.0f - Js * y * y * y) * (1.0f / 3.0f);
    const v8f a = mu * (y * y);
    const v8f bterm = (K * (Js - 1.0f) - a * I1 * (1.0f / 3.0f)) / Js;
    // P = a F + bterm cof; H = -V P Dm^-T; inverted elements get none.
    const v8f scale = ok ? zero - volume[t] : zero;
    for (int r = 0; r < 3; ++r) {
      const v8f P0 = a * F[r][0] + bterm * cof[r][0], P1 = a * F[r][1] + bterm * cof[r][1],
                P2 = a * F[r][2] + bterm * cof[r][2];
      const v8f H0 = scale * (P0 * D[0] + P1 * D[1] + P2 * D[2]);
      const v8f H1 = scale * (P0 * D[3] + P1 * D[4] + P2 * D[5]);
      const v8f H2 = scale * (P0 * D[6] + P1 * D[7] + P2 * D[8]);
      force[v[1]][r] += H0;
      force[v[2]][r] += H1;
      force[v[3]][r] += H2;
      force[v[0]][r] -= H0 + H1 + H2;
    }
  }
  return bad;
}

}  // namespace

CubeKernel::CubeKernel(const TetMesh& mesh) : mesh_(mesh) {
  if (mesh.shapes.size() != 10 || mesh.tets.size() != 5 * std::size_t(mesh.num_batches()))
    throw std::invalid_argument("the cube kernel serves the rectangular lattice only");
  bool seen[2] = {false, false};
  for (int b = 0; b < mesh.num_batches(); ++b) {
    // Unwrapped corner positions relative to the cube's lowest corner.
    Eigen::Vector3d p[5][4], lo = Eigen::Vector3d::Constant(1e300);
    for (int t = 0; t < 5; ++t)
      for (int v = 0; v < 4; ++v) {
        const Tet& tet = mesh.tets[std::size_t(5 * b + t)];
        p[t][v] = Eigen::Map<const Eigen::Vector3d>(&mesh.rest[3 * std::size_t(tet.node[v])]) +
                  image_offset(mesh, tet.image, v);
        lo = lo.cwiseMin(p[t][v]);
      }
    const int parity = mesh.tets[std::size_t(5 * b)].shape / 5;
    for (int t = 0; t < 5; ++t)
      for (int v = 0; v < 4; ++v) {
        const Eigen::Vector3d d = p[t][v] - lo;
        const int c = int(std::lround(d.x() / mesh.dx)) + 2 * int(std::lround(d.y() / mesh.dy)) +
                      4 * int(std::lround(d.z() / mesh.a));
        if (!seen[parity]) local_[parity][t][v] = c;
        else if (local_[parity][t][v] != c) throw std::logic_error("cubes of one parity differ in their split");
      }
    seen[parity] = true;
  }
}

void CubeKernel::set_shapes(const GrownShapes& shapes, const NeoHookean& material) {
  for (int p = 0; p < 2; ++p)
    for (int t = 0; t < 5; ++t) {
      const int s = p * 5 + t;  // build_rect_lattice's shape numbering
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) dm_inv_[p][t][3 * r + k] = float(shapes.dm_inv[std::size_t(s)](r, k));
      volume_[p][t] = float(shapes.volume[std::size_t(s)]);
    }
  mu_ = float(material.mu);
  K_ = float(material.K);
}

double CubeKernel::bytes_per_tet() const {
  return 0.0;  // corners come from (i, j, k); only the 2 x 5 shapes are kept
}

std::int64_t CubeKernel::add_forces(const double* x, double* f) const {
  const TetMesh& m = mesh_;
  const int nx = m.nx, ny = m.ny, nz = m.nz, half = nx / 2;
  // Slabs of whole rows of cubes, an even number of them fixed by ny alone:
  // even slabs first, then odd ones, so slabs running at once share no
  // node, and every node gets its additions in one order for any thread
  // count. Within a slab the nodes stay in cache while their cubes pass.
  const int slabs = std::max(2, (ny / 2) & ~1);
  std::int64_t inverted = 0;
  for (int phase = 0; phase < 2; ++phase) {
#pragma omp parallel for schedule(static) reduction(+ : inverted)
    for (int sl = phase; sl < slabs; sl += 2) {
      const int j0 = sl * ny / slabs, j1 = (sl + 1) * ny / slabs;
      alignas(32) v8f rel[kChunk][8][3];
      alignas(32) v8f force[kChunk][8][3];
      alignas(32) v8i bad[kChunk];
      std::int32_t node[kChunk][kLanes][8];
      for (int j = j0; j < j1; ++j)
        for (int k = 0; k < nz - 1; ++k)
          for (int parity = 0; parity < 2; ++parity) {
            // Cubes i = i_first, i_first + 2, ... of this parity along the row.
            const int i_first = (parity - j - k) & 1;
            const int groups = (half + kLanes - 1) / kLanes;
            for (int g0 = 0; g0 < groups; g0 += kChunk) {
              const int g1 = std::min(groups, g0 + kChunk);
              // Gather, compute, scatter: lanes written one float at a time
              // are read as vectors only after the writes have retired.
              for (int g = g0; g < g1; ++g)
                for (int l = 0; l < kLanes; ++l) {
                  const int mcube = std::min(g * kLanes + l, half - 1);  // padding repeats the last cube
                  const int i = i_first + 2 * mcube;
                  std::int32_t* nd = node[g - g0][l];
                  for (int c = 0; c < 8; ++c) {
                    const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + (c >> 2);
                    nd[c] = std::int32_t((ck * ny + (cj == ny ? 0 : cj)) * nx + (ci == nx ? 0 : ci));
                  }
                  const double* p0 = x + 3 * std::size_t(nd[0]);
                  for (int c = 0; c < 8; ++c) {
                    const double* pc = x + 3 * std::size_t(nd[c]);
                    const double ox = (i + (c & 1) == nx) ? m.box_x : 0.0;
                    const double oy = (j + ((c >> 1) & 1) == ny) ? m.box_y : 0.0;
                    rel[g - g0][c][0][l] = float(pc[0] + ox - p0[0]);
                    rel[g - g0][c][1][l] = float(pc[1] + oy - p0[1]);
                    rel[g - g0][c][2][l] = float(pc[2] - p0[2]);
                  }
                }
              for (int g = g0; g < g1; ++g) {
                for (int c = 0; c < 8; ++c)
                  for (int r = 0; r < 3; ++r) force[g - g0][c][r] = v8f{};
                bad[g - g0] = tets_of_cubes(local_[parity], dm_inv_[parity], volume_[parity], mu_, K_, rel[g - g0],
                                            force[g - g0]);
              }
              for (int g = g0; g < g1; ++g) {
                const int count = std::min(kLanes, half - g * kLanes);
                for (int l = 0; l < count; ++l) {
                  inverted += bad[g - g0][l];
                  for (int c = 0; c < 8; ++c)
                    for (int r = 0; r < 3; ++r)
                      f[3 * std::size_t(node[g - g0][l][c]) + std::size_t(r)] += double(force[g - g0][c][r][l]);
                }
              }
            }
          }
    }
  }
  return inverted;
}

}  // namespace sulci
