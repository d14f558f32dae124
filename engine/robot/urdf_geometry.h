#pragma once
// Internal to engine/robot/ (exposes urdfdom types): a URDF <collision><geometry> as a
// CollisionElement, with mesh files found next to the URDF, loaded through engine/mesh_import
// and reduced to their convex hull. A mesh used by several links is loaded once.

#include "engine/robot/robot_description.h"

#include <urdf_model/link.h>

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace griplab::engine {

/// Where a URDF mesh reference points: "file://" URIs and plain paths as written (relative
/// ones against `urdf_dir`); "package://NAME/REST" as `urdf_dir`/REST, since griplab keeps a
/// robot's meshes beside its URDF and has no ROS package path.
[[nodiscard]] std::filesystem::path resolve_mesh_path(const std::filesystem::path& urdf_dir,
                                                      const std::string& uri);

class UrdfGeometryLoader final {
 public:
  explicit UrdfGeometryLoader(std::filesystem::path urdf_dir) : urdf_dir_(std::move(urdf_dir)) {}

  /// Fills the shape fields of `out` (its T_L_C is the caller's). On a bad shape or an
  /// unusable mesh, appends a problem naming `link` and returns false.
  bool convert(const urdf::Geometry& geometry, const std::string& link, CollisionElement& out,
               std::vector<std::string>& problems);

 private:
  bool convert_mesh(const urdf::Mesh& mesh, const std::string& link, CollisionElement& out,
                    std::vector<std::string>& problems);

  std::filesystem::path urdf_dir_;
  /// (file, scale) -> hull points [m]
  std::map<std::pair<std::string, std::string>, std::vector<Eigen::Vector3d>> hulls_;
};

}  // namespace griplab::engine
