#include "sim/io/vtu_export.h"

#include <zlib.h>

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.h"
#include "sim/dynamics/simulation.h"

namespace sulci {

namespace {

// Uncompressed bytes per zlib block (VTK's own writer uses 32 KiB; larger
// blocks compress a little better and any size reads back). zlib's fastest
// level: on a sulcified state's doubles it gives files 1 % larger than the
// default level in half the time.
constexpr std::size_t kBlockBytes = std::size_t(1) << 16;

void append_number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g ", v);
  out += buf;
}

template <class T>
void append_number(std::string& out, T v) {
  if constexpr (std::is_floating_point_v<T>)
    append_number(out, double(v));
  else {
    out += std::to_string(static_cast<long long>(v));
    out += ' ';
  }
}

void append_u64(std::string& out, std::uint64_t v) {
  // Little endian, as the file's byte_order says, whatever the host.
  for (int b = 0; b < 8; ++b) out += char((v >> (8 * b)) & 0xff);
}

// The arrays of one file, written as ASCII inside their tags or as
// compressed blocks collected for the appended section.
class VtuArrays {
 public:
  explicit VtuArrays(VtuFormat format) : format_(format) {}

  // `per_line`: values per line of ASCII text (0: the components). VTK
  // reads the cell arrays only as single-component arrays, so connectivity
  // is one component written four to a line.
  template <class T>
  void add(std::string& xml, const char* type, const char* name, int components,
           const std::vector<T>& values, int per_line = 0) {
    if (per_line == 0) per_line = components;
    xml += "<DataArray type=\"";
    xml += type;
    xml += "\" Name=\"";
    xml += name;
    xml += '"';
    if (components > 1) xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    if (format_ == VtuFormat::kAscii) {
      xml += " format=\"ascii\">\n";
      for (std::size_t k = 0; k < values.size(); ++k) {
        append_number(xml, values[k]);
        if (per_line > 1 && (k + 1) % std::size_t(per_line) == 0) xml += '\n';
      }
      if (per_line <= 1) xml += '\n';
      xml += "</DataArray>\n";
      return;
    }
    xml += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
    std::string raw(values.size() * sizeof(T), '\0');
    if (!raw.empty()) std::memcpy(raw.data(), values.data(), raw.size());
    compress_into_appended(raw);
  }

  const std::string& appended() const { return appended_; }

 private:
  // VTK's compressed layout with UInt64 headers: the number of blocks, the
  // uncompressed block size, the size of the last block, then each block's
  // compressed size; the blocks follow.
  void compress_into_appended(const std::string& raw) {
    const std::size_t blocks = (raw.size() + kBlockBytes - 1) / kBlockBytes;
    const std::size_t last = raw.size() - (blocks > 0 ? (blocks - 1) * kBlockBytes : 0);
    std::vector<std::string> packed(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t size = b + 1 == blocks ? last : kBlockBytes;
      uLongf out_size = compressBound(uLong(size));
      packed[b].resize(out_size);
      if (compress2(reinterpret_cast<Bytef*>(packed[b].data()), &out_size,
                    reinterpret_cast<const Bytef*>(raw.data() + b * kBlockBytes), uLong(size),
                    Z_BEST_SPEED) != Z_OK)
        throw std::runtime_error("zlib could not compress a VTU array");
      packed[b].resize(out_size);
    }
    append_u64(appended_, blocks);
    append_u64(appended_, kBlockBytes);
    append_u64(appended_, blocks > 0 ? last : 0);
    for (const std::string& p : packed) append_u64(appended_, p.size());
    for (const std::string& p : packed) appended_ += p;
  }

  VtuFormat format_;
  std::string appended_;
};

}  // namespace

std::string vtu_text(const Simulation& sim, VtuFormat format) {
  const TetMesh& m = sim.mesh();
  const auto& x = sim.state().x;
  // Points: every node, then one copy per (node, image) a seam element needs.
  std::vector<std::array<int, 2>> point_of;  // (node, image bits x | y << 1)
  for (int n = 0; n < m.num_nodes(); ++n) point_of.push_back({n, 0});
  std::map<std::pair<int, int>, int> copies;
  std::vector<std::int64_t> connectivity(4 * m.tets.size());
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
      connectivity[4 * t + std::size_t(v)] = p;
    }
  }
  const std::size_t np = point_of.size(), nc = m.tets.size();
  std::vector<double> positions(3 * np), displacement(3 * np);
  std::vector<std::uint8_t> contact_flag(np);
  const auto& contact = sim.contact_flags();
  const int s0 = m.first_surface_node();
  for (std::size_t p = 0; p < np; ++p) {
    const auto [n, image] = point_of[p];
    const std::size_t k = 3 * std::size_t(n);
    const double offset[3] = {(image & 1) ? m.box_x : 0.0, (image & 2) ? m.box_y : 0.0, 0.0};
    for (int d = 0; d < 3; ++d) {
      positions[3 * p + std::size_t(d)] = x[k + std::size_t(d)] + offset[d];
      displacement[3 * p + std::size_t(d)] = x[k + std::size_t(d)] - m.rest[k + std::size_t(d)];
    }
    contact_flag[p] = (n >= s0 && contact[std::size_t(n - s0)]) ? 1 : 0;
  }
  // Per element: J, energy density and Cauchy stress of the grown state.
  std::vector<double> J(nc), W(nc), stress(9 * nc);
  const GrownShapes& shapes = sim.grown_shapes();
  for (std::size_t t = 0; t < nc; ++t) {
    const Tet& tet = m.tets[t];
    const Eigen::Matrix3d F = edge_matrix(m, tet, x.data()) * shapes.dm_inv[tet.shape];
    J[t] = F.determinant();
    W[t] = J[t] > 0.0 ? sim.material().energy_density(F) : 0.0;
    const Eigen::Matrix3d sigma =
        J[t] > 0.0 ? sim.material().cauchy_stress(F) : Eigen::Matrix3d::Zero();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) stress[9 * t + std::size_t(3 * r + c)] = sigma(r, c);
  }
  std::vector<std::int64_t> offsets(nc);
  for (std::size_t t = 0; t < nc; ++t) offsets[t] = std::int64_t(4 * (t + 1));
  const std::vector<std::uint8_t> types(nc, 10);  // VTK_TETRA

  const bool binary = format != VtuFormat::kAscii;
  std::string out = kVtuSignature;
  out += binary ? " type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
                  "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n"
                : " type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(np) +
         "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n";
  VtuArrays arrays(format);
  // The real arrays in the precision asked for.
  auto add_real = [&](const char* name, int components, const std::vector<double>& values) {
    if (format != VtuFormat::kBinaryFloat32) {
      arrays.add(out, "Float64", name, components, values);
      return;
    }
    const std::vector<float> rounded(values.begin(), values.end());
    arrays.add(out, "Float32", name, components, rounded);
  };
  out += "<Points>\n";
  add_real("positions", 3, positions);
  out += "</Points>\n<PointData Scalars=\"contact\" Vectors=\"displacement\">\n";
  add_real("displacement", 3, displacement);
  arrays.add(out, "UInt8", "contact", 1, contact_flag);
  out += "</PointData>\n<CellData Scalars=\"J\">\n";
  add_real("J", 1, J);
  add_real("energy_density", 1, W);
  add_real("stress", 9, stress);
  out += "</CellData>\n<Cells>\n";
  arrays.add(out, "Int64", "connectivity", 1, connectivity, 4);
  arrays.add(out, "Int64", "offsets", 1, offsets);
  arrays.add(out, "UInt8", "types", 1, types);
  out += "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
  if (binary) {
    out += "<AppendedData encoding=\"raw\">\n_";
    out += arrays.appended();
    out += "\n</AppendedData>\n";
  }
  out += "</VTKFile>\n";
  return out;
}

void write_vtu(const std::string& path, const Simulation& sim, VtuFormat format) {
  write_file_atomically(path, vtu_text(sim, format));
}

}  // namespace sulci
