#include "sim/io/vtu_export.h"

#include <Eigen/Dense>
#include <array>
#include <cstdio>
#include <map>
#include <vector>

#include "common/atomic_file.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g ", v);
  out += buf;
}

}  // namespace

std::string vtu_text(const Simulation& sim) {
  const TetMesh& m = sim.mesh();
  const auto& x = sim.state().x;
  // Points: every node, then one copy per (node, image) a seam element needs.
  std::vector<std::array<int, 2>> point_of;  // (node, image bits x | y << 1)
  for (int n = 0; n < m.num_nodes(); ++n) point_of.push_back({n, 0});
  std::map<std::pair<int, int>, int> copies;
  std::vector<std::array<int, 4>> cells(m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const Tet& tet = m.tets[t];
    for (int v = 0; v < 4; ++v) {
      const int image = (tet.image >> (2 * v)) & 3;
      int p = tet.node[v];
      if (image) {
        auto [it, fresh] = copies.try_emplace({tet.node[v], image}, int(point_of.size()));
        if (fresh) point_of.push_back({tet.node[v], image});
        p = it->second;
      }
      cells[t][std::size_t(v)] = p;
    }
  }
  const auto& contact = sim.contact_flags();
  const int s0 = m.first_surface_node();
  std::string out;
  out.reserve(200 * point_of.size() + 300 * m.tets.size());
  char head[256];
  std::snprintf(head, sizeof head,
                "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
                "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" "
                "NumberOfCells=\"%zu\">\n",
                point_of.size(), m.tets.size());
  out += head;
  out +=
      "<Points>\n<DataArray type=\"Float64\" Name=\"positions\" NumberOfComponents=\"3\" "
      "format=\"ascii\">\n";
  auto offset = [&](int image) {
    return Eigen::Vector3d((image & 1) ? m.box_x : 0.0, (image & 2) ? m.box_y : 0.0, 0.0);
  };
  for (const auto& [n, image] : point_of) {
    const Eigen::Vector3d p =
        Eigen::Map<const Eigen::Vector3d>(&x[3 * std::size_t(n)]) + offset(image);
    for (int d = 0; d < 3; ++d) append_number(out, p[d]);
    out += "\n";
  }
  out += "</DataArray>\n</Points>\n<PointData Scalars=\"contact\" Vectors=\"displacement\">\n";
  out +=
      "<DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" "
      "format=\"ascii\">\n";
  for (const auto& [n, image] : point_of) {
    for (int d = 0; d < 3; ++d)
      append_number(out, x[3 * std::size_t(n) + std::size_t(d)] -
                             m.rest[3 * std::size_t(n) + std::size_t(d)]);
    out += "\n";
  }
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"contact\" format=\"ascii\">\n";
  for (const auto& [n, image] : point_of)
    out += (n >= s0 && contact[std::size_t(n - s0)]) ? "1 " : "0 ";
  out += "\n</DataArray>\n</PointData>\n<CellData Scalars=\"J\">\n";
  // Per element: J, energy density and Cauchy stress of the grown state.
  std::string j_text, w_text, s_text;
  const GrownShapes& shapes = sim.grown_shapes();
  for (const Tet& tet : m.tets) {
    const Eigen::Matrix3d F = edge_matrix(m, tet, x.data()) * shapes.dm_inv[tet.shape];
    const double J = F.determinant();
    append_number(j_text, J);
    append_number(w_text, J > 0.0 ? sim.material().energy_density(F) : 0.0);
    const Eigen::Matrix3d sigma =
        J > 0.0 ? sim.material().cauchy_stress(F) : Eigen::Matrix3d::Zero();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) append_number(s_text, sigma(r, c));
    s_text += "\n";
  }
  out += "<DataArray type=\"Float64\" Name=\"J\" format=\"ascii\">\n" + j_text + "\n</DataArray>\n";
  out += "<DataArray type=\"Float64\" Name=\"energy_density\" format=\"ascii\">\n" + w_text +
         "\n</DataArray>\n";
  out +=
      "<DataArray type=\"Float64\" Name=\"stress\" NumberOfComponents=\"9\" format=\"ascii\">\n" +
      s_text +
      "</DataArray>\n</CellData>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
      "format=\"ascii\">\n";
  for (const auto& c : cells) {
    for (int p : c) {
      out += std::to_string(p);
      out += ' ';
    }
    out += "\n";
  }
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 1; t <= cells.size(); ++t) {
    out += std::to_string(4 * t);
    out += ' ';
  }
  out += "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < cells.size(); ++t) out += "10 ";  // VTK_TETRA
  out += "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

void write_vtu(const std::string& path, const Simulation& sim) {
  write_file_atomically(path, vtu_text(sim));
}

}  // namespace sulci
