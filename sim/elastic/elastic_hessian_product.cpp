#include "sim/elastic/elastic_hessian_product.h"

#include <Eigen/Dense>

#include "sim/mesh/batch_slabs.h"

namespace sulci {

ElasticHessianProduct::ElasticHessianProduct(const TetMesh& mesh)
    : mesh_(mesh), slabs_(batch_slabs(mesh)) {}

void ElasticHessianProduct::add(const GrownShapes& shapes, const NeoHookean& material,
                                const double* x, const double* v, double* out) const {
  const TetMesh& mesh = mesh_;
  for_each_tet_by_slab(mesh, slabs_, [&](const Tet& tet) {
    const Eigen::Matrix3d& dm_inv = shapes.dm_inv[tet.shape];
    const Eigen::Matrix3d F = edge_matrix(mesh, tet, x) * dm_inv;
    const double J = F.determinant();
    if (!(J > 0.0)) return;
    // A displacement has no periodic image to apply.
    Eigen::Matrix3d dds;
    const double* v0 = v + 3 * std::size_t(tet.node[0]);
    for (int e = 0; e < 3; ++e) {
      const double* ve = v + 3 * std::size_t(tet.node[std::size_t(e) + 1]);
      for (int r = 0; r < 3; ++r) dds(r, e) = ve[r] - v0[r];
    }
    const Eigen::Matrix3d dF = dds * dm_inv;
    // dP = alpha dF - 2/3 alpha (F (G:dF) + G (F:dF)) + gg G (G:dF) - c G dF^T G
    // (the contraction of neo_hookean_tangent() with dF), G = F^-T.
    const Eigen::Matrix3d G = F.inverse().transpose();
    const double I1 = F.squaredNorm();
    const double alpha = material.mu * inv_cbrt_squared(J);
    const double gg = 2.0 / 9.0 * alpha * I1 + material.K * J;
    const double c_ = material.K * (J - 1.0) - alpha * I1 / 3.0;
    const double gdf = (G.array() * dF.array()).sum(), fdf = (F.array() * dF.array()).sum();
    const Eigen::Matrix3d dP = alpha * dF - (2.0 / 3.0 * alpha * gdf) * F +
                               (gg * gdf - 2.0 / 3.0 * alpha * fdf) * G -
                               c_ * (G * dF.transpose() * G);
    // Vertex v receives vol dP D_v^T, D's rows -sum(dm_inv rows), then dm_inv's.
    const Eigen::Matrix3d h = shapes.volume[tet.shape] * (dP * dm_inv.transpose());
    double* o0 = out + 3 * std::size_t(tet.node[0]);
    for (int e = 0; e < 3; ++e) {
      double* oe = out + 3 * std::size_t(tet.node[std::size_t(e) + 1]);
      for (int r = 0; r < 3; ++r) {
        oe[r] += h(r, e);
        o0[r] -= h(r, e);
      }
    }
  });
}

}  // namespace sulci
