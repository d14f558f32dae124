#include "engine/mesh_import.h"

#include "engine/input_error.h"
#include "engine/mass_properties.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace griplab::engine {
namespace {

// A triangle counts as degenerate when twice its area is at most this fraction of its
// longest edge squared (its height is below ~1e-12 of its size): zero up to rounding.
constexpr double kDegenerateAreaRatio = 1e-12;
// A closed mesh must enclose more than this fraction of its bounding box volume.
constexpr double kMinVolumeFraction = 1e-12;

constexpr std::array<const char*, 6> kSupportedExtensions = {".obj", ".stl", ".ply",
                                                             ".gltf", ".glb", ".dae"};

std::string describe(const std::filesystem::path& file) {
  return "mesh file '" + file.string() + "'";
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem) {
  throw InputError(describe(file) + ": " + problem);
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
      m.d3, m.d4;
  return out;
}

// Collects the triangles of every mesh referenced below `node`, in `node_to_file` coordinates
// scaled by `scale_to_m`, welding bit-identical positions (NaN never compares equal, so
// non-finite vertices stay separate and are reported by index later).
class SceneCollector {
 public:
  explicit SceneCollector(double scale_to_m) : scale_to_m_(scale_to_m) {}

  void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent) {
    const Eigen::Matrix4d node_to_file = parent * to_eigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      add_mesh(*scene.mMeshes[node.mMeshes[i]], node_to_file);
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) {
      collect(scene, *node.mChildren[i], node_to_file);
    }
  }

  std::size_t skipped_faces() const { return skipped_faces_; }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  void add_mesh(const aiMesh& ai_mesh, const Eigen::Matrix4d& mesh_to_file) {
    // Only vertices used by a triangle are kept, so stray points do not widen the bounds.
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> index_of(ai_mesh.mNumVertices, kUnused);
    auto index = [&](unsigned v) {
      if (index_of[v] == kUnused) {
        const aiVector3D& p = ai_mesh.mVertices[v];
        const Eigen::Vector4d p_file = mesh_to_file * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
        index_of[v] = weld(scale_to_m_ * p_file.head<3>());
      }
      return index_of[v];
    };
    for (unsigned f = 0; f < ai_mesh.mNumFaces; ++f) {
      const aiFace& face = ai_mesh.mFaces[f];
      if (face.mNumIndices != 3) {  // points and lines left by aiProcess_Triangulate
        ++skipped_faces_;
        continue;
      }
      mesh_.triangles.push_back(
          {index(face.mIndices[0]), index(face.mIndices[1]), index(face.mIndices[2])});
    }
  }

  std::uint32_t weld(const Eigen::Vector3d& p_m) {
    const auto key = std::make_tuple(p_m.x(), p_m.y(), p_m.z());
    const bool finite = p_m.allFinite();
    if (finite) {
      if (auto it = index_by_position_.find(key); it != index_by_position_.end()) {
        return it->second;
      }
    }
    const auto index = static_cast<std::uint32_t>(mesh_.vertices_m.size());
    mesh_.vertices_m.push_back(p_m);
    if (finite) index_by_position_.emplace(key, index);
    return index;
  }

  double scale_to_m_;
  TriangleMesh mesh_;
  std::map<std::tuple<double, double, double>, std::uint32_t> index_by_position_;
  std::size_t skipped_faces_ = 0;
};

const aiScene* read_scene(Assimp::Importer& importer, const std::filesystem::path& file) {
  // Only positions matter: dropping normals, UVs and colours lets JoinIdenticalVertices weld
  // by position (STL, for instance, gives every corner one normal per facet).
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS |
                                  aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  return importer.ReadFile(file.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                              aiProcess_JoinIdenticalVertices);
}

void check_finite(const std::filesystem::path& file, const TriangleMesh& mesh) {
  for (std::size_t v = 0; v < mesh.vertices_m.size(); ++v) {
    if (!mesh.vertices_m[v].allFinite()) {
      fail(file, "vertex " + std::to_string(v) + " is not finite: " +
                     format_vector(mesh.vertices_m[v]) + " m; expected finite coordinates");
    }
  }
}

// The power of ten times `scale_to_m` closest to it that brings `largest_m` into range.
double suggest_scale(double scale_to_m, double largest_m, const MeshImportOptions& options) {
  double best = 0.0;
  for (int k = 1; k <= 12 && best == 0.0; ++k) {
    for (double factor : {std::pow(10.0, -k), std::pow(10.0, k)}) {
      const double side_m = largest_m * factor;
      if (side_m >= options.min_extent_m && side_m <= options.max_extent_m) {
        best = scale_to_m * factor;
        break;
      }
    }
  }
  return best;
}

void check_extent(const std::filesystem::path& file, const TriangleMesh& mesh,
                  const MeshImportOptions& options) {
  const Eigen::Vector3d size_m = mesh.max_corner_m() - mesh.min_corner_m();
  const double largest_m = size_m.maxCoeff();
  if (largest_m >= options.min_extent_m && largest_m <= options.max_extent_m) return;
  std::ostringstream out;
  out << "bounding box is " << size_m.x() << " x " << size_m.y() << " x " << size_m.z()
      << " m after scale_to_m = " << options.scale_to_m << " (largest side " << largest_m
      << " m); expected the largest side between " << options.min_extent_m << " m and "
      << options.max_extent_m << " m. Is the scale wrong?";
  if (const double hint = suggest_scale(options.scale_to_m, largest_m, options); hint > 0.0) {
    out << " (scale_to_m = " << hint << " would make it " << largest_m * hint / options.scale_to_m
        << " m)";
  }
  fail(file, out.str());
}

bool is_degenerate(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return true;
  const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
  const Eigen::Vector3d& b = mesh.vertices_m[t[1]];
  const Eigen::Vector3d& c = mesh.vertices_m[t[2]];
  const double longest_sq =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return (b - a).cross(c - a).norm() <= kDegenerateAreaRatio * longest_sq;
}

void check_degenerate(const std::filesystem::path& file, const TriangleMesh& mesh) {
  std::size_t count = 0;
  std::size_t first = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (is_degenerate(mesh, mesh.triangles[t]) && count++ == 0) first = t;
  }
  if (count == 0) return;
  const auto& t = mesh.triangles[first];
  fail(file, std::to_string(count) + " degenerate (zero-area) triangle(s) of " +
                 std::to_string(mesh.triangles.size()) + ", the first is triangle " +
                 std::to_string(first) + " (vertices " + std::to_string(t[0]) + ", " +
                 std::to_string(t[1]) + ", " + std::to_string(t[2]) +
                 " after welding); expected every triangle to have a positive area");
}

void check_closed(const std::filesystem::path& file, TriangleMesh& mesh) {
  const EdgeDefects defects = find_edge_defects(mesh);
  if (defects.boundary + defects.non_manifold + defects.misoriented > 0) {
    fail(file, "mesh is not closed: " + std::to_string(defects.boundary) +
                   " boundary edge(s) (used by one triangle), " +
                   std::to_string(defects.non_manifold) +
                   " non-manifold edge(s) (used by three or more), " +
                   std::to_string(defects.misoriented) +
                   " inconsistently wound edge(s); expected a closed surface where every edge "
                   "is shared by exactly two triangles wound the same way (or "
                   "require_closed = false)");
  }
  const double volume_m3 = signed_volume_m3(mesh);
  const Eigen::Vector3d size_m = mesh.max_corner_m() - mesh.min_corner_m();
  const double box_m3 = size_m.prod();
  if (!(std::abs(volume_m3) > kMinVolumeFraction * box_m3)) {
    std::ostringstream out;
    out << "closed mesh encloses no volume (" << volume_m3 << " m^3, bounding box " << box_m3
        << " m^3); expected a solid";
    fail(file, out.str());
  }
  if (volume_m3 < 0.0) {  // consistently wound, but inside out
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
}

}  // namespace

void MeshImportOptions::validate() const {
  std::string problems;
  auto add = [&problems](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  if (!(std::isfinite(scale_to_m) && scale_to_m > 0.0)) {
    add("scale_to_m = " + std::to_string(scale_to_m) + " (expected a positive finite number)");
  }
  if (!(std::isfinite(min_extent_m) && min_extent_m > 0.0)) {
    add("min_extent_m = " + std::to_string(min_extent_m) + " (expected > 0)");
  }
  if (!(std::isfinite(max_extent_m) && max_extent_m >= min_extent_m)) {
    add("max_extent_m = " + std::to_string(max_extent_m) + " (expected >= min_extent_m = " +
        std::to_string(min_extent_m) + ")");
  }
  if (!problems.empty()) throw std::invalid_argument("MeshImportOptions: " + problems);
}

EdgeDefects find_edge_defects(const TriangleMesh& mesh) {
  // For each undirected edge (low, high): how often it is traversed low->high and high->low.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<int, 2>> uses;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t from = t[static_cast<std::size_t>(k)];
      const std::uint32_t to = t[static_cast<std::size_t>((k + 1) % 3)];
      auto& count = uses[std::minmax(from, to)];
      ++count[from < to ? 0 : 1];
    }
  }
  EdgeDefects defects;
  for (const auto& [edge, count] : uses) {
    const int total = count[0] + count[1];
    if (total == 1) {
      ++defects.boundary;
    } else if (total > 2) {
      ++defects.non_manifold;
    } else if (count[0] != 1) {
      ++defects.misoriented;
    }
  }
  return defects;
}

bool is_closed(const TriangleMesh& mesh) {
  const EdgeDefects d = find_edge_defects(mesh);
  return !mesh.triangles.empty() && d.boundary == 0 && d.non_manifold == 0 && d.misoriented == 0;
}

TriangleMesh load_mesh(const std::filesystem::path& file, const MeshImportOptions& options) {
  options.validate();
  std::error_code error;
  if (!std::filesystem::exists(file, error)) fail(file, "not found");
  if (!std::filesystem::is_regular_file(file, error)) fail(file, "is not a regular file");
  const std::string ext = lower_extension(file);
  if (std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), ext) ==
      kSupportedExtensions.end()) {
    fail(file, "unsupported format '" + ext +
                   "'; expected one of .obj, .stl, .ply, .gltf, .glb, .dae");
  }

  Assimp::Importer importer;
  const aiScene* scene = read_scene(importer, file);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    fail(file, std::string("cannot be read as ") + ext.substr(1) + ": assimp says \"" +
                   importer.GetErrorString() + "\"; expected a valid " + ext.substr(1) +
                   " file");
  }

  SceneCollector collector(options.scale_to_m);
  collector.collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity());
  const std::size_t skipped = collector.skipped_faces();
  TriangleMesh mesh = collector.take();
  if (mesh.triangles.empty()) {
    fail(file, "has no triangles (" + std::to_string(scene->mNumMeshes) + " mesh(es), " +
                   std::to_string(skipped) +
                   " point/line primitive(s)); expected a surface made of triangles");
  }
  check_finite(file, mesh);
  check_extent(file, mesh, options);
  check_degenerate(file, mesh);
  if (options.require_closed) check_closed(file, mesh);
  return mesh;
}

}  // namespace griplab::engine
