// The external validation set: every YCB scan in /work/shared/meshes/ycb (see its README)
// must load as a closed mesh whose counts, bounds, volume and centroid match MANIFEST.tsv,
// which was computed independently (a stand-alone Python parser).

#include "engine/mass_properties.h"
#include "engine/mesh_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

const fs::path kYcbDir = "/work/shared/meshes/ycb";
constexpr double kVolumeTolerance = 0.005;    // relative
constexpr double kCentroidTolerance = 0.005;  // relative to the bounding-box diagonal
constexpr double kManifestRounding_m = 1e-6;  // the manifest prints 6 decimals of metres

using Row = std::map<std::string, std::string>;

std::vector<Row> read_manifest(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> columns;
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, '\t');) fields.push_back(field);
    if (columns.empty()) {
      columns = fields;
      continue;
    }
    Row row;
    for (std::size_t i = 0; i < columns.size() && i < fields.size(); ++i)
      row[columns[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

Eigen::Vector3d parse_vector(const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}

TEST(YcbMeshesTest, LoadClosedWithTheManifestsVolumeAndCentroid) {
  if (!fs::exists(kYcbDir / "MANIFEST.tsv"))
    GTEST_SKIP() << kYcbDir << " (the YCB meshes) is absent";
  const std::vector<Row> rows = read_manifest(kYcbDir / "MANIFEST.tsv");
  ASSERT_EQ(rows.size(), 20u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.at("file"));
    const TriangleMesh mesh = load_mesh(kYcbDir / row.at("file"));  // closed, or it throws
    EXPECT_TRUE(is_closed(mesh));
    // The README: welding identical vertices changes nothing in these files.
    EXPECT_EQ(mesh.vertices_m.size(), std::stoul(row.at("vertices")));
    EXPECT_EQ(mesh.triangles.size(), std::stoul(row.at("faces")));
    const Eigen::Vector3d min_m = parse_vector(row.at("bbox_min_m"));
    const Eigen::Vector3d max_m = parse_vector(row.at("bbox_max_m"));
    EXPECT_LE((mesh.min_corner_m() - min_m).cwiseAbs().maxCoeff(), kManifestRounding_m);
    EXPECT_LE((mesh.max_corner_m() - max_m).cwiseAbs().maxCoeff(), kManifestRounding_m);

    const MassProperties p = compute_mass_properties(mesh, std::stod(row.at("mass_kg")));
    const double volume_m3 = std::stod(row.at("volume_m3"));
    EXPECT_NEAR(p.volume_m3, volume_m3, kVolumeTolerance * volume_m3);
    const Eigen::Vector3d com_m = parse_vector(row.at("com_uniform_density_m"));
    EXPECT_LE((p.com_m - com_m).norm(), kCentroidTolerance * (max_m - min_m).norm())
        << "centroid " << p.com_m.transpose() << ", manifest " << com_m.transpose();
  }
}

}  // namespace
}  // namespace griplab::engine
