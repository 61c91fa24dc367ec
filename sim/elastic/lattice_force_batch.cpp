// The fast pass's arithmetic: slabs of float rows, cells in vector lanes.
#include "sim/elastic/lattice_force_batch.h"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

// The vector helpers below never cross a library boundary, so the note
// that their ABI depends on the target (-Wpsabi) does not apply.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace sulci {

namespace {

// One vector register of floats: 16 lanes where the target has AVX-512, else
// 8 (GCC's vector extensions lower them to whatever the target offers).
#if defined(__AVX512F__)
constexpr int kLanes = 16;
#else
constexpr int kLanes = 8;
#endif
typedef float vf __attribute__((vector_size(4 * kLanes)));
typedef int vi __attribute__((vector_size(4 * kLanes)));

// Lane shuffles with the lane patterns spelled out at compile time
// (__builtin_shufflevector: GCC 12 and clang alike).
template <std::size_t... I>
vf even_lanes(vf lo, vf hi, std::index_sequence<I...>) {
  return __builtin_shufflevector(lo, hi, int(2 * I)...);
}
template <std::size_t... I>
vf odd_lanes(vf lo, vf hi, std::index_sequence<I...>) {
  return __builtin_shufflevector(lo, hi, int(2 * I + 1)...);
}
// Interleave e and o from lane From of each: e[From] o[From] e[From+1] ...
template <std::size_t From, std::size_t... I>
vf interleave_from(vf e, vf o, std::index_sequence<I...>) {
  return __builtin_shufflevector(e, o, int((I & 1) ? kLanes + From + I / 2 : From + I / 2)...);
}
using Lanes = std::make_index_sequence<kLanes>;
template <std::size_t... I>
constexpr vi lane_numbers(std::index_sequence<I...>) {
  return vi{int(I)...};
}

vf load(const float* p) {
  vf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void store(float* p, vf v) {
  std::memcpy(p, &v, sizeof v);
}

// The eight corners of kLanes cubes from a slab of float rows (xyz planes
// `plane` apart): node rows q[0..3], even corners from the even columns at
// `col`, odd ones from the odd columns.
inline void load_corners(const float* slab, std::size_t plane, const std::size_t* q,
                         std::size_t col, vf (*out)[3]) {
  for (int p = 0; p < 4; ++p)
    for (int r = 0; r < 3; ++r) {
      const float* src = slab + r * plane + q[p] + col;
      const vf lo = load(src), hi = load(src + kLanes);
      out[2 * p][r] = even_lanes(lo, hi, Lanes{});
      out[2 * p + 1][r] = odd_lanes(lo, hi, Lanes{});
    }
}

// Lane l of every third float from element From of a, b, c (3 kLanes
// floats in a row): a[From + 3 l] across the three vectors.
constexpr int third_first(int l, int from) {
  return 3 * l + from < 2 * kLanes ? 3 * l + from : 0;
}
constexpr int third_second(int l, int from) {
  return 3 * l + from < 2 * kLanes ? l : kLanes + 3 * l + from - 2 * kLanes;
}
template <int From, std::size_t... I>
vf every_third(vf a, vf b, vf c, std::index_sequence<I...>) {
  const vf ab = __builtin_shufflevector(a, b, third_first(int(I), From)...);
  return __builtin_shufflevector(ab, c, third_second(int(I), From)...);
}
// The inverse for two columns: element q of 3 kLanes (vector M of three)
// takes lane q / 3 of c0 where q % 3 = 0, of c1 where it is 1, else 0.
constexpr int spread_index(int q) {
  return q % 3 == 1 ? kLanes + q / 3 : q / 3;
}
template <int M, std::size_t... I>
vf spread_thirds(vf c0, vf c1, std::index_sequence<I...>) {
  const vf both = __builtin_shufflevector(c0, c1, spread_index(M * kLanes + int(I))...);
  const vi keep = vi{((M * kLanes + int(I)) % 3 != 2 ? -1 : 0)...};
  return keep ? both : vf{};
}

// Corners of kLanes prism cells, one every third column from `col`: the
// +i corners are the next column.
inline void load_corners3(const float* slab, std::size_t plane, const std::size_t* q,
                          std::size_t col, vf (*out)[3]) {
  for (int p = 0; p < 4; ++p)
    for (int r = 0; r < 3; ++r) {
      const float* src = slab + r * plane + q[p] + col;
      const vf a = load(src), b = load(src + kLanes), c = load(src + 2 * kLanes);
      out[2 * p][r] = every_third<0>(a, b, c, Lanes{});
      out[2 * p + 1][r] = every_third<1>(a, b, c, Lanes{});
    }
}

// G = (edges of p from corner v[0]) Dm^-1: the deformation gradient of
// positions, its rate of velocities.
inline void edge_gradient(const vf (*p)[3], const int* v, const float* D, vf (*G)[3]) {
  for (int r = 0; r < 3; ++r) {
    const vf e1 = p[v[1]][r] - p[v[0]][r], e2 = p[v[2]][r] - p[v[0]][r],
             e3 = p[v[3]][r] - p[v[0]][r];
    for (int k = 0; k < 3; ++k) G[r][k] = e1 * D[0 * 3 + k] + e2 * D[1 * 3 + k] + e3 * D[2 * 3 + k];
  }
}

// The same for a diagonal Dm^-1 (its diagonal d): F's columns are the
// edges scaled.
inline void diagonal_edge_gradient(const vf (*p)[3], const int* v, const float* d, vf (*G)[3]) {
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) G[r][k] = (p[v[k + 1]][r] - p[v[0]][r]) * d[k];
}

// The Tets tetrahedra of kLanes cells: forces added to force[corner][xyz];
// lanes where `live` is 0 get none. Returns -1 per lane for each inverted
// element. Viscous: also the stress eta sym(Fdot F^-1) of the corner
// velocities' edges `vel` (the reference pass's tet_viscous).
template <int Tets, bool Viscous>
vi tets_of_cells(const int (*local)[4], const float (*dm_inv)[9], const float* volume,
                 const bool* diagonal, float mu, float K, float eta, const vf (*rel)[3],
                 const vf (*vel)[3], vi live, vf (*force)[3]) {
  vi bad = vi{};
  const vf zero = vf{}, one = zero + 1.0f;
  for (int t = 0; t < Tets; ++t) {
    const int* v = local[t];
    const float* D = dm_inv[t];
    const bool diag = diagonal[t];
    const float d[3] = {D[0], D[4], D[8]};
    // F = Ds Dm^-1, Ds's columns the edges from corner v[0].
    vf F[3][3];
    if (diag)
      diagonal_edge_gradient(rel, v, d, F);
    else
      edge_gradient(rel, v, D, F);
    // Cofactor matrix J F^-T from the columns of F.
    vf cof[3][3];
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      cof[0][k] = F[1][k1] * F[2][k2] - F[2][k1] * F[1][k2];
      cof[1][k] = F[2][k1] * F[0][k2] - F[0][k1] * F[2][k2];
      cof[2][k] = F[0][k1] * F[1][k2] - F[1][k1] * F[0][k2];
    }
    const vf J = F[0][0] * cof[0][0] + F[1][0] * cof[1][0] + F[2][0] * cof[2][0];
    const vi ok = (J > zero) & live;
    bad += live & ~ok;  // -1 where a live element is inverted
    const vf Js = ok ? J : one;
    vf I1 = zero;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) I1 += F[r][k] * F[r][k];
    // y = J^(-1/3): a first guess from the float's bits (exponent over -3,
    // within 4 % for any normal J), then two third-order steps: with
    // e = J y^3 - 1, y <- y (1 - e/3 + 2 e^2/9), each cubing the error
    // (1.0e-7 at worst for J in e^-6..e^6, against 1.9e-7 for three Newton
    // steps, in fewer products and a shorter chain).
    const vf bits = __builtin_convertvector((vi)Js, vf);
    const vi guess = __builtin_convertvector(1419967118.0f - bits * (1.0f / 3.0f), vi);
    vf y = (vf)guess;
    for (int it = 0; it < 2; ++it) {
      const vf e = (Js * y) * (y * y) - 1.0f;
      y = (y * e) * (e * (2.0f / 9.0f) - 1.0f / 3.0f) + y;
    }
    const vf y2 = y * y;
    const vf a = mu * y2;
    // 1 / J = y^3: no division.
    const vf bterm = (K * (Js - 1.0f) - a * I1 * (1.0f / 3.0f)) * (y2 * y);
    // P = a F + bterm cof; H = -V P Dm^-T; inverted and dead lanes get none.
    const vf scale = ok ? zero - volume[t] : zero;
    // Viscous: P += sigma cof, sigma = eta sym(l), l = Fdot F^-1 = Fdot cof^T / J.
    vf Pv[3][3] = {};
    if constexpr (Viscous) {
      vf Fd[3][3];
      if (diag)
        diagonal_edge_gradient(vel, v, d, Fd);
      else
        edge_gradient(vel, v, D, Fd);
      const vf inv_J = y2 * y;
      vf l[3][3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          l[r][c] = (Fd[r][0] * cof[c][0] + Fd[r][1] * cof[c][1] + Fd[r][2] * cof[c][2]) * inv_J;
      vf sigma[3][3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) sigma[r][c] = (0.5f * eta) * (l[r][c] + l[c][r]);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
          Pv[r][k] = sigma[r][0] * cof[0][k] + sigma[r][1] * cof[1][k] + sigma[r][2] * cof[2][k];
    }
    // Diagonal: H's columns are P's scaled by -V d (zero where not ok).
    const vf sd0 = scale * d[0], sd1 = scale * d[1], sd2 = scale * d[2];
    for (int r = 0; r < 3; ++r) {
      const vf P0 = a * F[r][0] + bterm * cof[r][0] + Pv[r][0],
               P1 = a * F[r][1] + bterm * cof[r][1] + Pv[r][1],
               P2 = a * F[r][2] + bterm * cof[r][2] + Pv[r][2];
      vf H0, H1, H2;
      if (diag) {
        H0 = P0 * sd0;
        H1 = P1 * sd1;
        H2 = P2 * sd2;
      } else {
        H0 = scale * (P0 * D[0] + P1 * D[1] + P2 * D[2]);
        H1 = scale * (P0 * D[3] + P1 * D[4] + P2 * D[5]);
        H2 = scale * (P0 * D[6] + P1 * D[7] + P2 * D[8]);
      }
      force[v[1]][r] += H0;
      force[v[2]][r] += H1;
      force[v[3]][r] += H2;
      force[v[0]][r] -= H0 + H1 + H2;
    }
  }
  return bad;
}

// How add_cube_forces cuts the layer: a row of one coordinate holds nx
// nodes, the periodic copy of node 0 and padding the last group's loads may
// reach; slabs of whole rows of cells, an even number of them fixed by ny
// alone. A group is kLanes cells of one type, `stride` columns apart.
struct SlabPlan {
  int groups, row_length, slabs, max_rows;
};
SlabPlan slab_plan(const CubeLattice& m, int stride) {
  SlabPlan p;
  p.groups = (m.nx / stride + kLanes - 1) / kLanes;
  p.row_length = stride * p.groups * kLanes + kLanes;
  p.slabs = std::max(2, (m.ny / 2) & ~1);
  p.max_rows = m.ny / p.slabs + 2;
  return p;
}

}  // namespace

int cube_vector_width() {
  return kLanes;
}

double cube_buffer_bytes(const CubeLattice& lattice, int stride, bool viscous) {
  const SlabPlan p = slab_plan(lattice, stride);
  return (viscous ? 3.0 : 2.0) * 3 * double(p.max_rows) * lattice.nz * p.row_length * sizeof(float);
}

namespace {

template <int Stride, int Tets, bool Viscous>
std::int64_t cell_forces(const CubeLattice& m, const CubeShapes& s, const double* x,
                         const double* vel, double* f, ForceMode mode) {
  const int nx = m.nx, ny = m.ny, nz = m.nz, per_row = nx / Stride;
  const SlabPlan plan = slab_plan(m, Stride);
  const int groups = plan.groups, L = plan.row_length, slabs = plan.slabs, max_rows = plan.max_rows;
  // Even slabs first, then odd ones: slabs running at once share no node,
  // and every node gets its additions in one order for any thread count.
  // Positions are kept in float as offsets from the lattice i dx, j dy, k hz
  // (hz the layer's current spacing at node 0; prism lattices shift odd
  // rows by half a column): small numbers keep their precision, and the
  // periodic copies equal the originals exactly.
  const double hx = m.dx, hy = m.dy, shift = Stride == 3 ? 0.5 * hx : 0.0;
  const double hz =
      nz > 1 ? (x[3 * std::size_t(nz - 1) * std::size_t(ny) * nx + 2] - x[2]) / (nz - 1) : m.a;
  // Lattice offsets of a cell's corners from its corner 0, by the parity of
  // its row (they differ only where rows are shifted).
  float offset[2][8][3];
  for (int jp = 0; jp < 2; ++jp)
    for (int c = 0; c < 8; ++c) {
      const int dj = (c >> 1) & 1;
      offset[jp][c][0] = float((c & 1) * hx + (((jp + dj) & 1) - jp) * shift);
      offset[jp][c][1] = float(dj * hy);
      offset[jp][c][2] = float((c >> 2) * hz);
    }
  const vi lane = lane_numbers(Lanes{});
  std::int64_t inverted = 0;
#pragma omp parallel reduction(+ : inverted)
  {
    const std::size_t buffer = 3 * std::size_t(max_rows) * nz * L;
    std::vector<float> pos(buffer, 0.0f), frc(buffer, 0.0f), vbuf(Viscous ? buffer : 0, 0.0f);
    for (int phase = 0; phase < 2; ++phase) {
#pragma omp for schedule(static)
      for (int sl = phase; sl < slabs; sl += 2) {
        const int j0 = sl * ny / slabs, j1 = (sl + 1) * ny / slabs, R = j1 - j0 + 1;
        const std::size_t plane = std::size_t(R) * nz * L;
        // The slab's node rows (the last may be the periodic copy of row 0).
        for (int jj = 0; jj < R; ++jj) {
          const int j = (j0 + jj) % ny;
          for (int k = 0; k < nz; ++k) {
            const double* xr = x + 3 * (std::size_t(k) * ny + j) * nx;
            float* X = pos.data() + std::size_t(jj * nz + k) * L;
            float *Y = X + plane, *Z = X + 2 * plane;
            const double xo = (j & 1) * shift, yo = j * hy, zo = k * hz;
            for (int i = 0; i < nx; ++i) {
              X[i] = float(xr[3 * i] - i * hx - xo);
              Y[i] = float(xr[3 * i + 1] - yo);
              Z[i] = float(xr[3 * i + 2] - zo);
            }
            X[nx] = X[0];
            Y[nx] = Y[0];
            Z[nx] = Z[0];
            if constexpr (Viscous) {
              const double* vr = vel + 3 * (std::size_t(k) * ny + j) * nx;
              float* VX = vbuf.data() + std::size_t(jj * nz + k) * L;
              float *VY = VX + plane, *VZ = VX + 2 * plane;
              for (int i = 0; i < nx; ++i) {
                VX[i] = float(vr[3 * i]);
                VY[i] = float(vr[3 * i + 1]);
                VZ[i] = float(vr[3 * i + 2]);
              }
              VX[nx] = VX[0];
              VY[nx] = VY[0];
              VZ[nx] = VZ[0];
            }
          }
        }
        std::fill(frc.begin(), frc.begin() + std::ptrdiff_t(3 * plane), 0.0f);
        for (int jj = 0; jj + 1 < R; ++jj)
          for (int k = 0; k + 1 < nz; ++k) {
            // Node rows of corners (c >> 1) = dy + 2 dz.
            const std::size_t q[4] = {
                std::size_t(jj * nz + k) * L, std::size_t((jj + 1) * nz + k) * L,
                std::size_t(jj * nz + k + 1) * L, std::size_t((jj + 1) * nz + k + 1) * L};
            const int j = j0 + jj;
            for (int cls = 0; cls < Stride; ++cls) {
              // Cubes: the class is the parity of i + j + k. Prisms: the
              // colour of corner (i, j), with the row's and layer's parity.
              const int type = Stride == 2 ? cls : 4 * cls + 2 * (j & 1) + (k & 1);
              const int i_first = Stride == 2 ? (cls - j - k) & 1 : (cls + j / 2 + j) % 3;
              for (int g = 0; g < groups; ++g) {
                // Cells i_first + Stride (g kLanes + lane): their corners
                // are columns col + Stride lane and the ones after.
                const std::size_t col = std::size_t(i_first + Stride * g * kLanes);
                vf rel[8][3];
                if constexpr (Stride == 2)
                  load_corners(pos.data(), plane, q, col, rel);
                else
                  load_corners3(pos.data(), plane, q, col, rel);
                const float(*off)[3] = offset[j & 1];
                for (int r = 0; r < 3; ++r) {
                  const vf base = rel[0][r];
                  for (int c = 0; c < 8; ++c) rel[c][r] = (rel[c][r] - base) + off[c][r];
                }
                vf velocity[Viscous ? 8 : 1][3];
                if constexpr (Viscous) {
                  if constexpr (Stride == 2)
                    load_corners(vbuf.data(), plane, q, col, velocity);
                  else
                    load_corners3(vbuf.data(), plane, q, col, velocity);
                }
                const vi live = lane < (per_row - g * kLanes);
                vf force[8][3] = {};
                const vi bad = tets_of_cells<Tets, Viscous>(s.local[type], s.dm_inv[type],
                                                            s.volume[type], s.diagonal[type], s.mu,
                                                            s.K, s.eta, rel, velocity, live, force);
                for (int l = 0; l < kLanes; ++l) inverted -= bad[l];
                for (int p = 0; p < 4; ++p)
                  for (int r = 0; r < 3; ++r) {
                    float* dst = frc.data() + r * plane + q[p] + col;
                    const vf e = force[2 * p][r], o = force[2 * p + 1][r];
                    if constexpr (Stride == 2) {
                      store(dst, load(dst) + interleave_from<0>(e, o, Lanes{}));
                      store(dst + kLanes,
                            load(dst + kLanes) + interleave_from<kLanes / 2>(e, o, Lanes{}));
                    } else {
                      store(dst, load(dst) + spread_thirds<0>(e, o, Lanes{}));
                      store(dst + kLanes, load(dst + kLanes) + spread_thirds<1>(e, o, Lanes{}));
                      store(dst + 2 * kLanes,
                            load(dst + 2 * kLanes) + spread_thirds<2>(e, o, Lanes{}));
                    }
                  }
              }
            }
          }
        // The slab's forces into f; the periodic copy's onto node 0. Even
        // slabs reach every row first, odd ones only their inner rows
        // first: those rows may be overwritten when f is not to be added to.
        for (int jj = 0; jj < R; ++jj) {
          const int j = (j0 + jj) % ny;
          const bool first_touch =
              mode == ForceMode::kAssign && (phase == 0 || (jj > 0 && jj < R - 1));
          for (int k = 0; k < nz; ++k) {
            double* fr = f + 3 * (std::size_t(k) * ny + j) * nx;
            const float* X = frc.data() + std::size_t(jj * nz + k) * L;
            const float *Y = X + plane, *Z = X + 2 * plane;
            if (first_touch)
              for (int i = 0; i < nx; ++i) {
                fr[3 * i] = double(X[i]);
                fr[3 * i + 1] = double(Y[i]);
                fr[3 * i + 2] = double(Z[i]);
              }
            else
              for (int i = 0; i < nx; ++i) {
                fr[3 * i] += double(X[i]);
                fr[3 * i + 1] += double(Y[i]);
                fr[3 * i + 2] += double(Z[i]);
              }
            fr[0] += double(X[nx]);
            fr[1] += double(Y[nx]);
            fr[2] += double(Z[nx]);
          }
        }
      }
    }
  }
  return inverted;
}

}  // namespace

std::int64_t add_cube_forces(const CubeLattice& m, const CubeShapes& s, const double* x,
                             const double* v, double* f, ForceMode mode) {
  const bool viscous = s.eta > 0.0f && v;
  if (s.stride == 3)
    return viscous ? cell_forces<3, 6, true>(m, s, x, v, f, mode)
                   : cell_forces<3, 6, false>(m, s, x, nullptr, f, mode);
  return viscous ? cell_forces<2, 5, true>(m, s, x, v, f, mode)
                 : cell_forces<2, 5, false>(m, s, x, nullptr, f, mode);
}

}  // namespace sulci
