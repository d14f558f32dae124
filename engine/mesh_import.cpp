#include "engine/mesh_import.h"

#include "engine/mesh_file_bounds.h"

#include "engine/input_error.h"
#include "engine/mass_properties.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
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

constexpr std::array<const char*, 6> kSupportedExtensions = {".obj",  ".stl", ".ply",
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
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

// Collects the triangles of every mesh referenced below a node, with the node transforms
// applied and multiplied by `scale_to_m`, and welds bit-identical positions across meshes.
// Non-finite vertices are counted (and never welded) so load_mesh can report them.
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
  /// Vertices that are not finite (in the file, or after the transforms), and the first one
  /// as written in the file.
  std::size_t non_finite() const { return non_finite_; }
  const Eigen::Vector3d& first_non_finite() const { return first_non_finite_; }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  void add_mesh(const aiMesh& ai_mesh, const Eigen::Matrix4d& mesh_to_file) {
    // Only vertices used by a triangle are kept, so stray points do not widen the bounds.
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> index_of(ai_mesh.mNumVertices, kUnused);
    auto index = [&](unsigned v) {
      if (index_of[v] == kUnused) {
        const aiVector3D& p = ai_mesh.mVertices[v];
        const Eigen::Vector3d p_mesh(p.x, p.y, p.z);
        const Eigen::Vector3d p_m = scale_to_m_ * (mesh_to_file * p_mesh.homogeneous()).head<3>();
        if (!p_m.allFinite() && non_finite_++ == 0) first_non_finite_ = p_mesh;
        index_of[v] = weld(p_m);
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
  std::size_t non_finite_ = 0;
  Eigen::Vector3d first_non_finite_ = Eigen::Vector3d::Zero();
};

[[noreturn]] void fail_unreadable(const std::filesystem::path& file,
                                  const Assimp::Importer& importer) {
  const std::string format = lower_extension(file).substr(1);
  fail(file, "cannot be read as " + format + ": assimp says \"" + importer.GetErrorString() +
                 "\"; expected a valid " + format + " file");
}

// A face that would crash assimp's post-processing: no indices, or an index out of range.
// Misparsed files have them, for example a binary PLY whose data starts with a newline byte
// (assimp issue #5341: everything after the header is shifted by one byte).
void check_faces(const std::filesystem::path& file, const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      const bool in_range = std::all_of(face.mIndices, face.mIndices + face.mNumIndices,
                                        [&](unsigned i) { return i < mesh.mNumVertices; });
      if (face.mNumIndices == 0 || !in_range) {
        const bool ply = lower_extension(file) == ".ply";
        fail(file, "is malformed: mesh " + std::to_string(m) + ", face " + std::to_string(f) +
                       " has " + std::to_string(face.mNumIndices) +
                       " vertex indices, not all below the mesh's " +
                       std::to_string(mesh.mNumVertices) +
                       " vertices; expected faces of 3 or more valid indices" +
                       (ply ? " (assimp 5.2 misreads a binary PLY whose data starts with a "
                              "newline byte, assimp issue #5341; an ASCII PLY avoids it)"
                            : ""));
      }
    }
  }
}

std::size_t count_faces(const aiScene& scene) {
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) faces += scene.mMeshes[m]->mNumFaces;
  return faces;
}

// Reads the file, checks its faces, then validates, triangulates and welds it.
const aiScene& read_scene(Assimp::Importer& importer, const std::filesystem::path& file) {
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  if (scene == nullptr || scene->mRootNode == nullptr) fail_unreadable(file, importer);
  check_faces(file, *scene);
  if (count_faces(*scene) == 0) {
    fail(file, "has no triangles (" + std::to_string(scene->mNumMeshes) +
                   " mesh(es) without faces); expected a surface made of triangles");
  }
  // Only positions matter: dropping normals, UVs and colours lets JoinIdenticalVertices weld
  // by position (STL, for instance, gives every corner one normal per facet).
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_RemoveComponent |
                                       aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) fail_unreadable(file, importer);
  return *scene;
}

// The unit a file is most likely written in, given that its largest side should be an
// object's size: of the common units that bring it into range, the one closest (in ratio)
// to the middle of the accepted range. Empty name if none does.
struct UnitGuess {
  const char* name = nullptr;
  double scale_to_m = 0.0;
};

UnitGuess guess_unit(double largest_file_units, const MeshImportOptions& options) {
  constexpr std::array<std::pair<const char*, double>, 4> kUnits = {
      {{"metres", 1.0}, {"centimetres", 0.01}, {"millimetres", 0.001}, {"inches", 0.0254}}};
  const double typical_m = std::sqrt(options.min_extent_m * options.max_extent_m);
  UnitGuess best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& [name, scale] : kUnits) {
    const double side_m = largest_file_units * scale;
    const double distance = std::abs(std::log(side_m / typical_m));
    if (side_m >= options.min_extent_m && side_m <= options.max_extent_m &&
        distance < best_distance) {
      best = {name, scale};
      best_distance = distance;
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
  const UnitGuess guess = guess_unit(largest_m / options.scale_to_m, options);
  if (guess.name != nullptr && guess.scale_to_m != options.scale_to_m) {
    out << " If the file is in " << guess.name << ", scale_to_m = " << guess.scale_to_m
        << " makes the largest side " << largest_m / options.scale_to_m * guess.scale_to_m << " m.";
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
                 std::to_string(first) + " with corners " + format_vector(mesh.vertices_m[t[0]]) +
                 ", " + format_vector(mesh.vertices_m[t[1]]) + ", " +
                 format_vector(mesh.vertices_m[t[2]]) +
                 " m; expected every triangle to have a positive area");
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
    add("max_extent_m = " + std::to_string(max_extent_m) +
        " (expected >= min_extent_m = " + std::to_string(min_extent_m) + ")");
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
    fail(file,
         "unsupported format '" + ext + "'; expected one of .obj, .stl, .ply, .gltf, .glb, .dae");
  }
  if (const std::string problem = mesh_file_bounds_problem(file, ext); !problem.empty()) {
    fail(file, problem);
  }

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene& scene = read_scene(importer, file);

  SceneCollector collector(options.scale_to_m);
  collector.collect(scene, *scene.mRootNode, Eigen::Matrix4d::Identity());
  const std::size_t skipped = collector.skipped_faces();
  TriangleMesh mesh = collector.take();
  if (mesh.triangles.empty()) {
    fail(file, "has no triangles (" + std::to_string(scene.mNumMeshes) + " mesh(es), " +
                   std::to_string(skipped) +
                   " point/line primitive(s)); expected a surface made of triangles");
  }
  if (collector.non_finite() > 0) {
    fail(file, std::to_string(collector.non_finite()) +
                   " vertex(es) are not finite, the first is " +
                   format_vector(collector.first_non_finite()) +
                   " in file units; expected finite coordinates");
  }
  check_extent(file, mesh, options);
  check_degenerate(file, mesh);
  if (options.require_closed) check_closed(file, mesh);
  return mesh;
}

}  // namespace griplab::engine
