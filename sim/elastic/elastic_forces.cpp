#include "sim/elastic/elastic_forces.h"

#include <Eigen/Dense>
#include <cmath>

namespace sulci {

GrownShapes grow_shapes(const TetMesh& mesh, const Eigen::Vector3d& growth) {
  GrownShapes g;
  for (const Eigen::Matrix3d& X : mesh.shapes) {
    const Eigen::Matrix3d dm = growth.asDiagonal() * X;
    g.dm_inv.push_back(dm.inverse());
    g.volume.push_back(dm.determinant() / 6.0);
  }
  return g;
}

Eigen::Matrix3d edge_matrix(const TetMesh& mesh, const Tet& tet, const double* x) {
  const Eigen::Vector3d p0 = Eigen::Map<const Eigen::Vector3d>(x + 3 * std::size_t(tet.node[0])) +
                             image_offset(mesh, tet.image, 0);
  Eigen::Matrix3d ds;
  for (int v = 1; v < 4; ++v)
    ds.col(v - 1) = Eigen::Map<const Eigen::Vector3d>(x + 3 * std::size_t(tet.node[v])) +
                    image_offset(mesh, tet.image, v) - p0;
  return ds;
}

TetResult tet_elastic(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm_inv, double volume,
                      const NeoHookean& material, bool want_energy) {
  TetResult r;
  const Eigen::Matrix3d F = ds * dm_inv;
  r.J = F.determinant();
  if (!(r.J > 0.0)) {
    // An inverted element has no defined energy; it is reported, not used.
    r.force.setZero();
    return r;
  }
  const double I1 = F.squaredNorm();
  const double j23 = inv_cbrt_squared(r.J);
  // Cofactor matrix = J F^-T, exact for 3x3.
  Eigen::Matrix3d cof;
  cof.col(0) = F.col(1).cross(F.col(2));
  cof.col(1) = F.col(2).cross(F.col(0));
  cof.col(2) = F.col(0).cross(F.col(1));
  const Eigen::Matrix3d FinvT = cof / r.J;
  const Eigen::Matrix3d P =
      material.mu * j23 * (F - (I1 / 3.0) * FinvT) + material.K * (r.J - 1.0) * FinvT;
  if (want_energy)
    r.energy =
        volume * (0.5 * material.mu * (I1 * j23 - 3.0) + material.K * (r.J - std::log(r.J) - 1.0));
  const Eigen::Matrix3d H = -volume * P * dm_inv.transpose();
  r.force.rightCols<3>() = H;
  r.force.col(0) = -H.rowwise().sum();
  return r;
}

Eigen::Matrix<double, 3, 4> tet_viscous(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dv,
                                        double eta) {
  const double det = ds.determinant();
  Eigen::Matrix<double, 3, 4> f;
  if (!(det > 0.0)) {
    f.setZero();
    return f;
  }
  const Eigen::Matrix3d ds_inv = ds.inverse();
  const Eigen::Matrix3d l = dv * ds_inv;
  const Eigen::Matrix3d sigma = eta * 0.5 * (l + l.transpose());
  const Eigen::Matrix3d H = -(det / 6.0) * sigma * ds_inv.transpose();
  f.rightCols<3>() = H;
  f.col(0) = -H.rowwise().sum();
  return f;
}

std::int64_t add_elastic_forces(const TetMesh& mesh, const GrownShapes& shapes,
                                const ElasticParams& params, const double* x, const double* v,
                                double* f, ElasticTally* tally, std::vector<double>* batch_energy) {
  const bool viscous = params.eta > 0.0 && v != nullptr;
  if (tally) batch_energy->assign(mesh.num_batches(), 0.0);
  std::int64_t inverted = 0;
  for (int c = 0; c < mesh.num_colors(); ++c) {
    const int b0 = mesh.color_start[c], b1 = mesh.color_start[c + 1];
#pragma omp parallel for schedule(static) reduction(+ : inverted)
    for (int b = b0; b < b1; ++b) {
      double e = 0.0;
      for (int t = mesh.batch_start[b]; t < mesh.batch_start[b + 1]; ++t) {
        const Tet& tet = mesh.tets[t];
        const Eigen::Matrix3d ds = edge_matrix(mesh, tet, x);
        const TetResult r = tet_elastic(ds, shapes.dm_inv[tet.shape], shapes.volume[tet.shape],
                                        params.material, tally != nullptr);
        Eigen::Matrix<double, 3, 4> force = r.force;
        if (!(r.J > 0.0)) ++inverted;
        e += r.energy;
        if (viscous) {
          Eigen::Matrix3d dv;
          const Eigen::Map<const Eigen::Vector3d> v0(v + 3 * std::size_t(tet.node[0]));
          for (int k = 1; k < 4; ++k)
            dv.col(k - 1) =
                Eigen::Map<const Eigen::Vector3d>(v + 3 * std::size_t(tet.node[k])) - v0;
          force += tet_viscous(ds, dv, params.eta);
        }
        for (int k = 0; k < 4; ++k)
          Eigen::Map<Eigen::Vector3d>(f + 3 * std::size_t(tet.node[k])) += force.col(k);
      }
      if (tally) (*batch_energy)[b] = e;
    }
  }
  if (tally) {
    double sum = 0.0;
    for (double e : *batch_energy) sum += e;
    tally->energy = sum;
    tally->inverted = inverted;
  }
  return inverted;
}

}  // namespace sulci
