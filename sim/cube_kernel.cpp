#include "sim/cube_kernel.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace sulci {

namespace {

constexpr int kLanes = 8;

}  // namespace

CubeKernel::CubeKernel(const TetMesh& mesh) : mesh_(mesh) {
  if (mesh.shapes.size() != 10 || mesh.tets.size() != 5 * std::size_t(mesh.num_batches()))
    throw std::invalid_argument("the cube kernel serves the rectangular lattice only");
  corners_.resize(std::size_t(mesh.num_batches()));
  wraps_.assign(std::size_t(mesh.num_batches()), 0);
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
        const Tet& tet = mesh.tets[std::size_t(5 * b + t)];
        const Eigen::Vector3d d = p[t][v] - lo;
        const int c = int(std::lround(d.x() / mesh.dx)) + 2 * int(std::lround(d.y() / mesh.dy)) +
                      4 * int(std::lround(d.z() / mesh.a));
        corners_[std::size_t(b)][std::size_t(c)] = tet.node[v];
        if ((tet.image >> (2 * v)) & 1) wraps_[std::size_t(b)] |= 1;
        if ((tet.image >> (2 * v + 1)) & 1) wraps_[std::size_t(b)] |= 2;
        if (!seen[parity]) local_[parity][t][v] = c;
        else if (local_[parity][t][v] != c) throw std::logic_error("cubes of one parity differ in their split");
      }
    seen[parity] = true;
  }
  for (int c = 0; c < mesh.num_colors(); ++c)
    color_parity_.push_back(std::uint8_t(mesh.tets[std::size_t(5 * mesh.color_start[std::size_t(c)])].shape / 5));
}

void CubeKernel::set_shapes(const GrownShapes& shapes, const NeoHookean& material) {
  for (int p = 0; p < 2; ++p)
    for (int t = 0; t < 5; ++t) {
      const int s = p * 5 + t;  // build_rect_lattice's shape numbering
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) shape_[p][t].dm_inv[3 * r + k] = float(shapes.dm_inv[std::size_t(s)](r, k));
      shape_[p][t].volume = float(shapes.volume[std::size_t(s)]);
    }
  mu_ = float(material.mu);
  K_ = float(material.K);
}

double CubeKernel::bytes_per_tet() const {
  return double(corners_.size() * sizeof(corners_[0]) + wraps_.size()) / double(mesh_.tets.size());
}

std::int64_t CubeKernel::add_forces(const double* x, double* f) const {
  // Eight lanes of floats: GCC's vector extension, one AVX register where
  // the target has it, lowered to narrower or scalar code elsewhere.
  typedef float v8f __attribute__((vector_size(4 * kLanes)));
  typedef int v8i __attribute__((vector_size(4 * kLanes)));
  const TetMesh& m = mesh_;
  std::int64_t inverted = 0;
  for (int color = 0; color < m.num_colors(); ++color) {
    const int b0 = m.color_start[std::size_t(color)], b1 = m.color_start[std::size_t(color) + 1];
    const int parity = color_parity_[std::size_t(color)];
    const int groups = (b1 - b0 + kLanes - 1) / kLanes;
#pragma omp parallel for schedule(static) reduction(+ : inverted)
    for (int g = 0; g < groups; ++g) {
      const int first = b0 + g * kLanes, count = std::min(kLanes, b1 - first);
      // Corner positions relative to corner 0 (formed in double), lanes innermost.
      v8f rel[8][3], force[8][3];
      for (int c = 0; c < 8; ++c)
        for (int r = 0; r < 3; ++r) force[c][r] = v8f{};
      for (int l = 0; l < kLanes; ++l) {
        const int b = first + (l < count ? l : 0);
        const auto& cn = corners_[std::size_t(b)];
        const std::uint8_t w = wraps_[std::size_t(b)];
        const double* p0 = x + 3 * std::size_t(cn[0]);
        for (int c = 0; c < 8; ++c) {
          const double* pc = x + 3 * std::size_t(cn[std::size_t(c)]);
          const double ox = ((w & 1) && (c & 1)) ? m.box_x : 0.0, oy = ((w & 2) && (c & 2)) ? m.box_y : 0.0;
          rel[c][0][l] = float(pc[0] + ox - p0[0]);
          rel[c][1][l] = float(pc[1] + oy - p0[1]);
          rel[c][2][l] = float(pc[2] - p0[2]);
        }
      }
      v8i bad = v8i{};
      const v8f zero = v8f{}, one = zero + 1.0f;
      for (int t = 0; t < 5; ++t) {
        const int* v = local_[parity][t];
        const ShapeConstants& s = shape_[parity][t];
        const float* D = s.dm_inv;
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
        // J^(-2/3): Newton for y = J^(-1/3) from y0 = 3 / (J + 2), which
        // lies below the root for every J > 0 (J y0^3 <= 1), so the steps
        // rise monotonically; six reach float precision for 0.05 < J < 20.
        v8f y = 3.0f / (Js + 2.0f);
        for (int it = 0; it < 6; ++it) y = y * (4.0f - Js * y * y * y) * (1.0f / 3.0f);
        const v8f a = mu_ * (y * y);
        const v8f bterm = (K_ * (Js - 1.0f) - a * I1 * (1.0f / 3.0f)) / Js;
        // P = a F + bterm cof; H = -V P Dm^-T; inverted elements get none.
        const v8f scale = ok ? zero - s.volume : zero;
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
      // Padding lanes repeat the first cube; only real ones count.
      for (int l = 0; l < count; ++l) {
        inverted += bad[l];
        const auto& cn = corners_[std::size_t(first + l)];
        for (int c = 0; c < 8; ++c)
          for (int r = 0; r < 3; ++r) f[3 * std::size_t(cn[std::size_t(c)]) + std::size_t(r)] += double(force[c][r][l]);
      }
    }
  }
  return inverted;
}

}  // namespace sulci
