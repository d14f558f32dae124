#include "engine/robot/urdf_geometry.h"

#include "engine/convex_decomposition.h"
#include "engine/input_error.h"
#include "engine/mesh_import.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace griplab::engine {
namespace {

namespace fs = std::filesystem;

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string scale_key(const Eigen::Vector3d& s) {
  std::ostringstream os;
  os.precision(17);
  os << s.x() << ' ' << s.y() << ' ' << s.z();
  return os.str();
}

/// The mesh's hull in metres: loaded at its largest scale (so mesh_import's size check sees
/// roughly the real size), then stretched per axis.
std::vector<Eigen::Vector3d> load_hull(const fs::path& file, const Eigen::Vector3d& scale) {
  const double s_max = scale.cwiseAbs().maxCoeff();
  MeshImportOptions options;
  options.scale_to_m = s_max;
  options.require_closed = false;  // only the hull is used
  TriangleMesh mesh = load_mesh(file, options);
  const Eigen::Vector3d stretch = scale / s_max;
  for (Eigen::Vector3d& v : mesh.vertices_m) v = v.cwiseProduct(stretch);
  try {
    return convex_hull_points(mesh, kMaxHullVertices);
  } catch (const std::invalid_argument& e) {
    throw InputError("mesh file '" + file.string() + "': no convex hull (" + e.what() + ")");
  }
}

}  // namespace

fs::path resolve_mesh_path(const fs::path& urdf_dir, const std::string& uri) {
  std::string path = uri;
  if (starts_with(uri, "file://")) {
    path = uri.substr(7);
  } else if (starts_with(uri, "package://")) {
    const std::string rest = uri.substr(10);
    const std::size_t slash = rest.find('/');
    path = slash == std::string::npos ? rest : rest.substr(slash + 1);
  }
  const fs::path p(path);
  return p.is_absolute() ? p : urdf_dir / p;
}

bool UrdfGeometryLoader::convert(const urdf::Geometry& geometry, const std::string& link,
                                 CollisionElement& out, std::vector<std::string>& problems) {
  const std::string who = "link '" + link + "': collision ";
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(geometry).dim;
      out.kind = CollisionKind::box;
      out.box_size_m = Eigen::Vector3d(d.x, d.y, d.z);
      if (out.box_size_m.minCoeff() > 0.0) return true;
      problems.push_back(who + "box size (" + scale_key(out.box_size_m) + ") must be > 0");
      return false;
    }
    case urdf::Geometry::SPHERE: {
      out.kind = CollisionKind::sphere;
      out.radius_m = static_cast<const urdf::Sphere&>(geometry).radius;
      if (out.radius_m > 0.0) return true;
      problems.push_back(who + "sphere radius " + std::to_string(out.radius_m) + " must be > 0");
      return false;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      out.kind = CollisionKind::cylinder;
      out.radius_m = c.radius;
      out.length_m = c.length;
      if (c.radius > 0.0 && c.length > 0.0) return true;
      problems.push_back(who + "cylinder radius " + std::to_string(c.radius) + " and length " +
                         std::to_string(c.length) + " must be > 0");
      return false;
    }
    case urdf::Geometry::MESH:
      return convert_mesh(static_cast<const urdf::Mesh&>(geometry), link, out, problems);
  }
  problems.push_back(who + "geometry of unknown type");
  return false;
}

bool UrdfGeometryLoader::convert_mesh(const urdf::Mesh& mesh, const std::string& link,
                                      CollisionElement& out, std::vector<std::string>& problems) {
  const std::string who = "link '" + link + "': collision mesh '" + mesh.filename + "'";
  out.kind = CollisionKind::mesh;
  out.mesh_file = resolve_mesh_path(urdf_dir_, mesh.filename);
  out.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!(out.mesh_scale.cwiseAbs().minCoeff() > 0.0) || !out.mesh_scale.allFinite()) {
    problems.push_back(who + ": scale (" + scale_key(out.mesh_scale) + ") must be non-zero");
    return false;
  }
  std::error_code ec;
  if (!fs::exists(out.mesh_file, ec)) {
    problems.push_back(who + " not found (looked for '" + out.mesh_file.string() + "')");
    return false;
  }
  const auto key = std::make_pair(out.mesh_file.string(), scale_key(out.mesh_scale));
  auto it = hulls_.find(key);
  if (it == hulls_.end()) {
    try {
      it = hulls_.emplace(key, load_hull(out.mesh_file, out.mesh_scale)).first;
    } catch (const InputError& e) {
      problems.push_back(who + ": " + e.what());
      return false;
    }
  }
  out.hull_points_C = it->second;
  return true;
}

}  // namespace griplab::engine
