#include "engine/mesh_import.h"

#include "engine/input_error.h"
#include "engine/mass_properties.h"
#include "tests/engine/test_shapes.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

// Coordinates pass through float32 in every format: compare at single precision.
constexpr double kFloatTolerance_m = 1e-6;
constexpr double kFloatRelativeTolerance = 1e-6;
const Eigen::Vector3d kBoxSize_m(0.03, 0.05, 0.07);  // distinct sides catch axis swaps
// Chosen so that no binary format starts its data with a newline byte (see
// BinaryPlyStartingWithANewlineByteNeverCrashes).
const Eigen::Vector3d kBoxCentre_m(0.012, -0.02, 0.035);

// A fresh directory per test, removed afterwards.
class MeshImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterized tests: "Name/param"
    dir_ = fs::temp_directory_path() /
           ("griplab_mesh_import_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& content) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  // The InputError message of loading `path`, or "" if it loads.
  static std::string load_error(const fs::path& path, const MeshImportOptions& options = {}) {
    try {
      (void)load_mesh(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// An aiScene holding `mesh` once per translation, each under its own child node.
std::unique_ptr<aiScene> make_scene(const TriangleMesh& mesh,
                                    const std::vector<Eigen::Vector3d>& node_offsets_m) {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { new aiMesh() };
  aiMesh& m = *scene->mMeshes[0];
  m.mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m.mMaterialIndex = 0;
  m.mNumVertices = static_cast<unsigned>(mesh.vertices_m.size());
  m.mVertices = new aiVector3D[m.mNumVertices];
  for (unsigned v = 0; v < m.mNumVertices; ++v) {
    const Eigen::Vector3d& p = mesh.vertices_m[v];
    m.mVertices[v] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()),
                                static_cast<ai_real>(p.z()));
  }
  m.mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m.mFaces = new aiFace[m.mNumFaces];
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    m.mFaces[f].mNumIndices = 3;
    m.mFaces[f].mIndices =
        new unsigned[3]{mesh.triangles[f][0], mesh.triangles[f][1], mesh.triangles[f][2]};
  }
  scene->mRootNode = new aiNode("root");
  aiNode& root = *scene->mRootNode;
  root.mNumChildren = static_cast<unsigned>(node_offsets_m.size());
  root.mChildren = new aiNode*[root.mNumChildren];
  for (unsigned n = 0; n < root.mNumChildren; ++n) {
    aiNode* child = new aiNode("part" + std::to_string(n));
    child->mParent = &root;
    const Eigen::Vector3d& t = node_offsets_m[n];
    aiMatrix4x4::Translation(aiVector3D(static_cast<ai_real>(t.x()), static_cast<ai_real>(t.y()),
                                        static_cast<ai_real>(t.z())),
                             child->mTransformation);
    child->mNumMeshes = 1;
    child->mMeshes = new unsigned[1]{0};
    root.mChildren[n] = child;
  }
  return scene;
}

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tol)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// One exported format: assimp's exporter id and the file extension.
struct Format {
  const char* exporter_id;
  const char* extension;
};

void PrintTo(const Format& format, std::ostream* out) { *out << format.exporter_id; }

class MeshImportFormatTest : public MeshImportTest, public ::testing::WithParamInterface<Format> {};

TEST_P(MeshImportFormatTest, ExportedBoxLoadsWithItsCountsAndBounds) {
  const Format format = GetParam();
  const auto scene = make_scene(test::make_box(kBoxSize_m, kBoxCentre_m), {{0.0, 0.0, 0.0}});
  const fs::path path = dir_ / (std::string("box.") + format.extension);
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene.get(), format.exporter_id, path.string()), aiReturn_SUCCESS)
      << exporter.GetErrorString();

  const TriangleMesh mesh = load_mesh(path);
  EXPECT_EQ(mesh.vertices_m.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  expect_near(mesh.min_corner_m(), kBoxCentre_m - 0.5 * kBoxSize_m, kFloatTolerance_m);
  expect_near(mesh.max_corner_m(), kBoxCentre_m + 0.5 * kBoxSize_m, kFloatTolerance_m);
  EXPECT_TRUE(is_closed(mesh));
  EXPECT_NEAR(signed_volume_m3(mesh), kBoxSize_m.prod(),
              kFloatRelativeTolerance * kBoxSize_m.prod());
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshImportFormatTest,
                         ::testing::Values(Format{"obj", "obj"}, Format{"stl", "stl"},
                                           Format{"stlb", "stl"}, Format{"ply", "ply"},
                                           Format{"plyb", "ply"}, Format{"gltf2", "gltf"},
                                           Format{"glb2", "glb"}, Format{"collada", "dae"}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.exporter_id);
                         });

TEST_F(MeshImportTest, MergesMeshesWithTheirNodeTransforms) {
  const Eigen::Vector3d offset_m(0.1, 0.0, 0.0);
  const auto scene = make_scene(test::make_box(kBoxSize_m), {Eigen::Vector3d::Zero(), offset_m});
  for (const char* id : {"glb2", "collada"}) {  // formats that keep the node hierarchy
    const fs::path path = dir_ / (std::string("two_boxes.") + (id[0] == 'g' ? "glb" : "dae"));
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene.get(), id, path.string()), aiReturn_SUCCESS);
    const TriangleMesh mesh = load_mesh(path);
    EXPECT_EQ(mesh.vertices_m.size(), 16u) << id;
    EXPECT_EQ(mesh.triangles.size(), 24u) << id;
    expect_near(mesh.min_corner_m(), -0.5 * kBoxSize_m, kFloatTolerance_m);
    expect_near(mesh.max_corner_m(), offset_m + 0.5 * kBoxSize_m, kFloatTolerance_m);
  }
}

const std::string kTetrahedronVertices = "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0 0 0.01\n";
const std::string kTetrahedronFaces = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

TEST_F(MeshImportTest, WeldsASurfaceSplitIntoSeveralObjects) {
  // OBJ objects get separate meshes with their own vertex copies; welding closes the seam.
  const fs::path path = write(
      "split.obj", kTetrahedronVertices + "o a\nf 1 3 2\nf 1 2 4\n" + "o b\nf 2 3 4\nf 3 1 4\n");
  const TriangleMesh mesh = load_mesh(path);
  EXPECT_EQ(mesh.vertices_m.size(), 4u);
  EXPECT_TRUE(is_closed(mesh));
}

TEST_F(MeshImportTest, AppliesScaleToMetres) {
  const fs::path path =
      write("tetra_mm.obj", "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\n" + kTetrahedronFaces);
  MeshImportOptions options;
  options.scale_to_m = 0.001;
  const TriangleMesh mesh = load_mesh(path, options);
  expect_near(mesh.max_corner_m(), Eigen::Vector3d(0.01, 0.01, 0.01), kFloatTolerance_m);
}

TEST_F(MeshImportTest, TurnsAnInsideOutMeshOutward) {
  const fs::path path =
      write("inverted.obj", kTetrahedronVertices + "f 1 2 3\nf 1 4 2\nf 2 4 3\nf 3 4 1\n");
  const TriangleMesh mesh = load_mesh(path);
  const double volume_m3 = 1e-6 / 6.0;  // legs of 0.01 m
  EXPECT_NEAR(signed_volume_m3(mesh), volume_m3, kFloatRelativeTolerance * volume_m3);
}

TEST_F(MeshImportTest, BinaryPlyStartingWithANewlineByteNeverCrashes) {
  // assimp 5.2 skips a newline byte right after a binary PLY's header (assimp issue #5341),
  // which shifts all data by one byte. Such a file must load correctly or be rejected.
  const std::vector<float> xyz = {-0.005f, 0, 0, 0.005f, 0, 0, 0, 0.01f, 0, 0, 0, 0.01f};
  const std::vector<std::array<int, 3>> faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  std::string content =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\n"
      "property list uchar int vertex_index\nend_header\n";
  content.append(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(float));
  for (const auto& f : faces) {
    content.push_back('\3');
    content.append(reinterpret_cast<const char*>(f.data()), sizeof(f));
  }
  ASSERT_EQ(content[content.find("end_header\n") + 11], '\n');  // -0.005f begins with 0x0a
  const fs::path path = write("newline_first.ply", content);
  try {
    const TriangleMesh mesh = load_mesh(path);
    expect_near(mesh.min_corner_m(), Eigen::Vector3d(-0.005, 0.0, 0.0), kFloatTolerance_m);
    expect_near(mesh.max_corner_m(), Eigen::Vector3d(0.005, 0.01, 0.01), kFloatTolerance_m);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("newline_first.ply"), std::string::npos) << e.what();
  }
}

TEST_F(MeshImportTest, MissingFile) {
  const std::string message = load_error(dir_ / "no_such_mesh.obj");
  EXPECT_NE(message.find("no_such_mesh.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST_F(MeshImportTest, UnsupportedExtension) {
  const std::string message = load_error(write("mesh.fbx", "anything"));
  EXPECT_NE(message.find("mesh.fbx"), std::string::npos) << message;
  EXPECT_NE(message.find("unsupported format '.fbx'"), std::string::npos) << message;
}

TEST_F(MeshImportTest, GarbageContent) {
  for (const char* name : {"garbage.ply", "garbage.stl", "garbage.dae"}) {
    const std::string message = load_error(write(name, "this is not a mesh\n\x01\x02\x03\n"));
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("cannot be read"), std::string::npos) << message;
    EXPECT_NE(message.find("assimp says"), std::string::npos) << message;
  }
}

TEST_F(MeshImportTest, NoFaces) {
  const std::string message = load_error(write("points.obj", kTetrahedronVertices));
  EXPECT_NE(message.find("points.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("has no triangles"), std::string::npos) << message;
}

TEST_F(MeshImportTest, NanVertex) {
  const std::string message = load_error(
      write("nan.obj", "v 0 0 0\nv 0.01 0 0\nv 0 nan 0\nv 0 0 0.01\n" + kTetrahedronFaces));
  EXPECT_NE(message.find("nan.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("1 vertex(es) are not finite, the first is (0, nan, 0)"),
            std::string::npos)
      << message;
}

TEST_F(MeshImportTest, DegenerateTriangle) {
  // A closed tetrahedron plus a sliver whose third corner lies on the line of the first two.
  const std::string message = load_error(
      write("sliver.obj", kTetrahedronVertices + "v 0.02 0 0\n" + kTetrahedronFaces + "f 1 2 5\n"));
  EXPECT_NE(message.find("sliver.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("1 degenerate (zero-area) triangle(s)"), std::string::npos) << message;
  EXPECT_NE(
      message.find("the first is triangle 4 with corners (0, 0, 0), (0.01, 0, 0), (0.02, 0, 0)"),
      std::string::npos)
      << message;
}

TEST_F(MeshImportTest, OpenMesh) {
  const fs::path path = write("open.obj", kTetrahedronVertices + "f 1 3 2\nf 1 2 4\nf 2 3 4\n");
  const std::string message = load_error(path);
  EXPECT_NE(message.find("open.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("not closed: 3 boundary edge(s)"), std::string::npos) << message;

  MeshImportOptions accept_open;
  accept_open.require_closed = false;
  EXPECT_EQ(load_mesh(path, accept_open).triangles.size(), 3u);
}

TEST_F(MeshImportTest, NonManifoldEdge) {
  // Two tetrahedra sharing the edge 1-2: that edge has four triangles.
  const std::string message = load_error(
      write("bowtie.obj", kTetrahedronVertices + "v 0.01 0.01 0\nv 0.01 0 -0.01\n" +
                              kTetrahedronFaces + "f 1 2 6\nf 2 5 6\nf 5 1 6\nf 1 5 2\n"));
  EXPECT_NE(message.find("bowtie.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("1 non-manifold edge(s)"), std::string::npos) << message;
}

TEST_F(MeshImportTest, InconsistentWinding) {
  const std::string message = load_error(
      write("flipped_face.obj", kTetrahedronVertices + "f 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"));
  EXPECT_NE(message.find("flipped_face.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("3 inconsistently wound edge(s)"), std::string::npos) << message;
}

TEST_F(MeshImportTest, ThousandTimesTooBigSuggestsMillimetres) {
  // A tetrahedron with 100 mm legs, written in millimetres and read as metres.
  const std::string message = load_error(
      write("millimetres.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\n" + kTetrahedronFaces));
  EXPECT_NE(message.find("millimetres.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("after scale_to_m = 1 (largest side 100 m)"), std::string::npos)
      << message;
  EXPECT_NE(message.find("in millimetres, scale_to_m = 0.001 makes the largest side 0.1 m"),
            std::string::npos)
      << message;
}

TEST_F(MeshImportTest, TooSmallSuggestsMetres) {
  MeshImportOptions options;
  options.scale_to_m = 1e-3;  // a file in metres read as millimetres
  const std::string message =
      load_error(write("tiny.obj", kTetrahedronVertices + kTetrahedronFaces), options);
  EXPECT_NE(message.find("tiny.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("(largest side 1e-05 m)"), std::string::npos) << message;
  EXPECT_NE(message.find("in metres, scale_to_m = 1 makes the largest side 0.01 m"),
            std::string::npos)
      << message;
}

TEST(MeshImportOptionsTest, RejectsBadOptions) {
  MeshImportOptions options;
  options.scale_to_m = 0.0;
  options.max_extent_m = 0.001;
  try {
    options.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scale_to_m = 0"), std::string::npos) << message;
    EXPECT_NE(message.find("max_extent_m = 0.001"), std::string::npos) << message;
  }
}

TEST(EdgeDefectsTest, CountsEachKind) {
  const TriangleMesh box = test::make_box(kBoxSize_m);
  EXPECT_TRUE(is_closed(box));
  TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_EQ(find_edge_defects(open).boundary, 3u);
  EXPECT_FALSE(is_closed(open));
  TriangleMesh twisted = box;
  std::swap(twisted.triangles[0][1], twisted.triangles[0][2]);
  EXPECT_EQ(find_edge_defects(twisted).misoriented, 3u);
}

}  // namespace
}  // namespace griplab::engine
