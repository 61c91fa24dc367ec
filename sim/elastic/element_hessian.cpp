#include "sim/elastic/element_hessian.h"

#include <Eigen/Dense>
#include <cmath>

#include "sim/core/psd_projection.h"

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

// An orthonormal basis of the vertex weights orthogonal to a translation
// (1, 1, 1, 1): the differences of the vertices, made orthonormal.
const Eigen::Matrix<double, 3, 4>& translation_free_basis() {
  static const Eigen::Matrix<double, 3, 4> q = [] {
    Eigen::Matrix<double, 3, 4> b;
    b << 1, -1, 0, 0, 1, 1, -2, 0, 1, 1, 1, -3;
    b.row(0) /= std::sqrt(2.0);
    b.row(1) /= std::sqrt(6.0);
    b.row(2) /= std::sqrt(12.0);
    return b;
  }();
  return q;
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
  if (exact) {
    // H[(v, i), (w, k)] = vol sum_jl D_vj A(i + 3j, k + 3l) D_wl: per pair of
    // axes (i, k) the 4 x 4 block D A_ik D^T.
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        Eigen::Matrix3d Aik;
        for (int j = 0; j < 3; ++j)
          for (int l = 0; l < 3; ++l) Aik(j, l) = A(i + 3 * j, k + 3 * l);
        const Eigen::Matrix4d b = volume * (D * Aik * D.transpose());
        for (int v = 0; v < 4; ++v)
          for (int w = 0; w < 4; ++w) (*exact)(3 * v + i, 3 * w + k) = b(v, w);
      }
  }
  if (surrogate) {
    // alpha I + gg vec(G) vec(G)^T gives alpha (D D^T)_vw d_ik + gg W_iv W_kw
    // with W = G D^T (G = F^-T).
    const double J = F.determinant();
    const double alpha = material.mu * inv_cbrt_squared(J);
    const Eigen::Matrix3d G = F.inverse().transpose();
    const double gg = 2.0 / 9.0 * alpha * F.squaredNorm() + material.K * J;
    const Eigen::Matrix4d dd = volume * alpha * (D * D.transpose());
    const Eigen::Matrix<double, 3, 4> W = G * D.transpose();
    for (int v = 0; v < 4; ++v)
      for (int w = 0; w < 4; ++w)
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k)
            (*surrogate)(3 * v + i, 3 * w + k) =
                (i == k ? dd(v, w) : 0.0) + volume * gg * W(i, v) * W(k, w);
  }
  if (projected) {
    // In the basis q (3 x 4) of translation-free vertex weights the element
    // is the 9 x 9 matrix M = vol B^T A B, with B mapping the basis
    // coefficient (m, i) (vertex weights q_m along axis i) to F:
    // dF_ij = Dq_mj. Projected there, it goes back by Q = q^T (x) I3.
    const Eigen::Matrix<double, 3, 4>& q = translation_free_basis();
    const Eigen::Matrix3d Dq = q * D;  // (m, j)
    Eigen::Matrix<double, 9, 9> B = Eigen::Matrix<double, 9, 9>::Zero();
    for (int m = 0; m < 3; ++m)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) B(i + 3 * j, 3 * m + i) = Dq(m, j);
    Eigen::Matrix<double, 9, 9> M = volume * (B.transpose() * A * B);
    M = 0.5 * (M + M.transpose());
    Eigen::Matrix<double, 12, 9> Q = Eigen::Matrix<double, 12, 9>::Zero();
    for (int v = 0; v < 4; ++v)
      for (int m = 0; m < 3; ++m)
        for (int i = 0; i < 3; ++i) Q(3 * v + i, 3 * m + i) = q(m, v);
    *projected = Q * project_psd<9>(M) * Q.transpose();
  }
}

Eigen::Matrix<double, 12, 12> tet_hessian(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv,
                                          double volume, const NeoHookean& material, bool project) {
  Eigen::Matrix<double, 12, 12> H;
  tet_hessians(ds, dm_inv, volume, material, project ? nullptr : &H, project ? &H : nullptr);
  return H;
}

}  // namespace sulci
