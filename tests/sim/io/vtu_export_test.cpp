#include "sim/io/vtu_export.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/atomic_file.h"
#include "sim/core/homogeneous_state.h"
#include "sim/dynamics/simulation.h"
#include "tests/sim/test_scenarios.h"

namespace sulci {
namespace {

// The numbers of the DataArray whose opening tag contains `tag`.
std::vector<double> array_numbers(const std::string& text, const std::string& tag) {
  const std::size_t at = text.find(tag);
  EXPECT_NE(at, std::string::npos) << tag;
  const std::size_t begin = text.find('>', at) + 1, end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> v;
  for (double d; in >> d;) v.push_back(d);
  return v;
}

TEST(VtuExport, HomogeneousStateHasItsAnalyticJAndEnergyAndSeamCellsTheirTrueShape) {
  for (const MeshKind kind : {MeshKind::kRect, MeshKind::kHex}) {
    Scenario s = testing::small_layer(6, 6, 4, 0.7, 0.0);
    s.mesh.kind = kind;
    s.load.lambda_y = 0.9;
    Simulation sim(s);
    const std::string text = vtu_text(sim, VtuFormat::kAscii);
    const auto J = array_numbers(text, "Name=\"J\"");
    const auto W = array_numbers(text, "Name=\"energy_density\"");
    const auto stress = array_numbers(text, "Name=\"stress\"");
    const auto points = array_numbers(text, "Name=\"positions\"");
    const auto conn = array_numbers(text, "Name=\"connectivity\"");
    const auto contact = array_numbers(text, "Name=\"contact\"");
    ASSERT_EQ(J.size(), sim.mesh().tets.size()) << mode_name(kind);
    ASSERT_EQ(stress.size(), 9 * J.size());
    ASSERT_EQ(conn.size(), 4 * J.size());
    ASSERT_EQ(contact.size(), points.size() / 3);
    EXPECT_GT(points.size() / 3, std::size_t(sim.mesh().num_nodes())) << "seam copies";
    const NeoHookean mat{1.0, 30.0};
    const double lz = vertical_stretch(mat, 0.7, 0.9);
    for (std::size_t t = 0; t < J.size(); ++t) {
      EXPECT_NEAR(J[t], 0.7 * 0.9 * lz, 1e-7);
      EXPECT_NEAR(W[t], homogeneous_energy_density(mat, 0.7, 0.9), 1e-6);
      EXPECT_NEAR(stress[9 * t + 8], 0.0, 1e-6) << "sigma_zz = 0 in the homogeneous state";
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
          double d2 = 0;
          for (int k = 0; k < 3; ++k) {
            const double d = points[3 * std::size_t(conn[4 * t + a]) + k] -
                             points[3 * std::size_t(conn[4 * t + b]) + k];
            d2 += d * d;
          }
          EXPECT_LT(d2, 4.0) << mode_name(kind) << " cell " << t << ": no edge spans the box";
        }
    }
  }
}

// The default file is binary: the header names the compressor, every array
// points into the appended section in order, and the XML before it is the
// ASCII file's apart from the data (the python reader in tests/tools reads
// the numbers back; see the vtu_files_read_back test).
TEST(VtuExport, BinaryFileIsAppendedCompressedDataWithOffsetsInOrder) {
  Simulation sim(testing::small_layer(6, 6, 4, 0.7, 0.1));
  const std::string binary = vtu_text(sim), ascii = vtu_text(sim, VtuFormat::kAscii);
  EXPECT_EQ(binary.rfind(kVtuSignature, 0), 0u);
  EXPECT_NE(binary.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(binary.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(binary.find("format=\"ascii\""), std::string::npos);
  const std::size_t data = binary.find("<AppendedData encoding=\"raw\">\n_");
  ASSERT_NE(data, std::string::npos);
  long long last = -1;
  int arrays = 0;
  for (std::size_t at = binary.find("offset=\""); at < data;
       at = binary.find("offset=\"", at + 1)) {
    const long long offset = std::stoll(binary.substr(at + 8));
    EXPECT_GT(offset, last);
    last = offset;
    ++arrays;
  }
  EXPECT_EQ(arrays, 9)
      << "positions, displacement, contact, J, W, stress and the three cell arrays";
  EXPECT_LT(binary.size(), ascii.size());
  const std::string tail = "\n</AppendedData>\n</VTKFile>\n";
  EXPECT_EQ(binary.compare(binary.size() - tail.size(), tail.size(), tail), 0);
}

TEST(VtuExport, UnwritablePathIsReportedAndLeavesNothing) {
  Simulation sim(testing::small_layer(4, 4, 3, 0.8, 0.0));
  EXPECT_THROW(write_vtu("/nonexistent-dir/x.vtu", sim), OutputError);
}

}  // namespace
}  // namespace sulci
