#include "sim/elastic/element_hessian.h"

#include <Eigen/Dense>
#include <cmath>

#include "sim/elastic/tangent_eigensystem.h"

namespace sulci {

Eigen::Matrix<double, 9, 9> neo_hookean_tangent(const Eigen::Matrix3d& F,
                                                const NeoHookean& material) {
  // P = alpha F - alpha I1/3 G + K (J - 1) G with alpha = mu J^(-2/3), G = F^-T;
  // dJ = J G:dF, dG = -G dF^T G, dI1 = 2 F:dF give
  // dP_ij/dF_kl = alpha d_ik d_jl - 2/3 alpha (F_ij G_kl + G_ij F_kl)
  //             + (2/9 alpha I1 + K J) G_ij G_kl - (K (J - 1) - alpha I1/3) G_il G_kj.
  const double J = F.determinant();
  const double I1 = F.squaredNorm();
  const double alpha = material.mu * inv_cbrt_squared(J);
  const Eigen::Matrix3d G = F.inverse().transpose();
  const double gg = 2.0 / 9.0 * alpha * I1 + material.K * J;
  const double c = material.K * (J - 1.0) - alpha * I1 / 3.0;
  Eigen::Matrix<double, 9, 9> A;
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
          A(i + 3 * j, k + 3 * l) = (i == k && j == l ? alpha : 0.0) -
                                    2.0 / 3.0 * alpha * (F(i, j) * G(k, l) + G(i, j) * F(k, l)) +
                                    gg * G(i, j) * G(k, l) - c * G(i, l) * G(k, j);
  return A;
}

namespace {

// The element block vol D A D^T of a tangent A over F's entries: per pair
// of axes (i, k) the 4 x 4 block D A_ik D^T, H[(v, i), (w, k)].
void to_vertices(const Eigen::Matrix<double, 9, 9>& A, const Eigen::Matrix<double, 4, 3>& D,
                 double volume, Eigen::Matrix<double, 12, 12>& out) {
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3d Aik;
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < 3; ++l) Aik(j, l) = A(i + 3 * j, k + 3 * l);
      const Eigen::Matrix4d b = volume * (D * Aik * D.transpose());
      for (int v = 0; v < 4; ++v)
        for (int w = 0; w < 4; ++w) out(3 * v + i, 3 * w + k) = b(v, w);
    }
}

}  // namespace

void tet_hessians(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv, double volume,
                  const NeoHookean& material, Eigen::Matrix<double, 12, 12>* exact,
                  Eigen::Matrix<double, 12, 12>* projected,
                  Eigen::Matrix<double, 12, 12>* surrogate) {
  if (exact) exact->setZero();
  if (projected) projected->setZero();
  if (surrogate) surrogate->setZero();
  const Eigen::Matrix3d F = ds * dm_inv;
  if (!(F.determinant() > 0.0)) return;
  // F_ij = sum_v x_vi D_vj with D's rows -sum(dm_inv rows), then dm_inv's.
  Eigen::Matrix<double, 4, 3> D;
  D.row(0) = -dm_inv.colwise().sum();
  D.bottomRows<3>() = dm_inv;
  const Eigen::Matrix<double, 9, 9> A = neo_hookean_tangent(F, material);
  if (exact) to_vertices(A, D, volume, *exact);
  if (surrogate) {
    // alpha I + gg vec(G) vec(G)^T gives alpha (D D^T)_vw d_ik + gg W_iv W_kw
    // with W = G D^T (G = F^-T).
    const double J = F.determinant();
    const double alpha = material.mu * inv_cbrt_squared(J);
    const Eigen::Matrix3d G = F.inverse().transpose();
    const double gg = 2.0 / 9.0 * alpha * F.squaredNorm() + material.K * J;
    const Eigen::Matrix4d dd = volume * alpha * (D * D.transpose());
    const Eigen::Matrix<double, 3, 4> W = G * D.transpose();
    // vec(W) has index i + 3 v, the block's row order.
    const Eigen::Map<const Eigen::Matrix<double, 12, 1>> w(W.data());
    surrogate->noalias() = (volume * gg) * w * w.transpose();
    for (int v = 0; v < 4; ++v)
      for (int u = 0; u < 4; ++u)
        for (int i = 0; i < 3; ++i) (*surrogate)(3 * v + i, 3 * u + i) += dd(v, u);
  }
  // The tangent without its negative modes (tangent_eigensystem.h) maps
  // to a PSD block: vol B^T A+ B for the linear map B from positions to F.
  if (projected) to_vertices(remove_negative_modes(F, material, A), D, volume, *projected);
}

Eigen::Matrix<double, 12, 12> tet_hessian(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv,
                                          double volume, const NeoHookean& material, bool project) {
  Eigen::Matrix<double, 12, 12> H;
  tet_hessians(ds, dm_inv, volume, material, project ? nullptr : &H, project ? &H : nullptr);
  return H;
}

}  // namespace sulci
