#pragma once
// A ray-casting mirror of a simulated scene (Embree 3): rigid bodies' surfaces, each in its own
// frame B, placed in the world W by a pose that can change between casts (an Embree instance
// per body over a scene that holds its geometry). Bodies are triangle meshes (exact for boxes,
// planes and mesh files) or exact spheres. Embree stores single-precision floats: a hit
// distance carries about 1e-7 of relative error.
//
// Ids: bodies are numbered 0, 1, ... in the order they are added; a miss reports kNoBody.

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <span>
#include <vector>

namespace griplab::engine {

/// The surface of one rigid body, frame B: triangles (vertex indices into vertices_B) and exact
/// spheres (centre xyz, radius).
struct RayBodyGeometry {
  std::vector<Eigen::Vector3d> vertices_B;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Eigen::Vector4d> spheres_B;

  /// Appends a box of full extents `size_m` placed at `T_B_box` (12 triangles, wound outward).
  void add_box(const Eigen::Isometry3d& T_B_box, const Eigen::Vector3d& size_m);
  [[nodiscard]] bool empty() const { return triangles.empty() && spheres_B.empty(); }
};

class RayScene final {
 public:
  static constexpr int kNoBody = -1;

  struct Hit {
    double t = 0.0;       ///< ray parameter of the hit: origin + t * direction
    int body = kNoBody;   ///< the body hit; kNoBody for a miss
    Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  ///< unit geometric normal, world axes
  };

  RayScene();
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// A body of any of the surfaces above. Returns its id. Throws std::invalid_argument for an
  /// empty geometry, a triangle naming a missing vertex or a radius <= 0.
  int add_body(const RayBodyGeometry& geometry);
  /// A body bounded by triangles (vertex indices into `vertices_B`, frame B). Returns its id.
  int add_triangles(const std::vector<Eigen::Vector3d>& vertices_B,
                    const std::vector<std::array<int, 3>>& triangles);
  /// An exact sphere of `radius_m` about B's origin. Returns its id.
  int add_sphere(double radius_m);
  /// A box of full extents `size_m` centred on B's origin (12 triangles). Returns its id.
  int add_box(const Eigen::Vector3d& size_m);
  void set_pose(int body, const Eigen::Isometry3d& T_W_B);
  [[nodiscard]] int body_count() const;

  /// Casts one ray per direction from `origin_W`, hits with t in [t_near, t_far]; directions
  /// need not be unit. `hits` has one entry per direction. Commits pending poses first.
  void intersect(const Eigen::Vector3d& origin_W, std::span<const Eigen::Vector3d> directions_W,
                 double t_near, double t_far, std::span<Hit> hits);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace griplab::engine
