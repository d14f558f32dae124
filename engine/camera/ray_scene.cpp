#include "engine/camera/ray_scene.h"

#include <embree3/rtcore.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace griplab::engine {

struct RayScene::Impl {
  struct Body {
    RTCScene scene = nullptr;       ///< the body's own geometry, frame B
    RTCGeometry instance = nullptr;  ///< its placement in the top scene
    Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  };

  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<Body> bodies;
  bool dirty = true;
  std::vector<RTCRayHit> rays;  // scratch, sized per cast

  Impl() {
    // One thread: trials run one per worker thread already, and a build stays deterministic.
    device = rtcNewDevice("threads=1");
    if (device == nullptr) throw std::runtime_error("Embree: cannot create a device");
    top = rtcNewScene(device);
  }
  ~Impl() {
    for (Body& b : bodies) {
      rtcReleaseGeometry(b.instance);
      rtcReleaseScene(b.scene);
    }
    rtcReleaseScene(top);
    rtcReleaseDevice(device);
  }

  int add(const std::vector<RTCGeometry>& parts) {
    Body b;
    b.scene = rtcNewScene(device);
    for (RTCGeometry geometry : parts) {
      rtcCommitGeometry(geometry);
      rtcAttachGeometry(b.scene, geometry);
      rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(b.scene);
    b.instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(b.instance, b.scene);
    const auto id = static_cast<unsigned>(bodies.size());
    rtcAttachGeometryByID(top, b.instance, id);
    bodies.push_back(b);
    place(id);
    return static_cast<int>(id);
  }

  void place(unsigned id) {
    Body& b = bodies[id];
    const Eigen::Matrix<float, 3, 4> m = b.T_W_B.matrix().topRows<3>().cast<float>();
    rtcSetGeometryTransform(b.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
    rtcCommitGeometry(b.instance);
    dirty = true;
  }

  void commit() {
    if (!dirty) return;
    rtcCommitScene(top);
    dirty = false;
  }
};

RayScene::RayScene() : impl_(std::make_unique<Impl>()) {}
RayScene::~RayScene() = default;

void RayBodyGeometry::add_box(const Eigen::Isometry3d& T_B_box, const Eigen::Vector3d& size_m) {
  const auto first = static_cast<int>(vertices_B.size());
  for (int k = 0; k < 8; ++k) {
    vertices_B.push_back(T_B_box * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * size_m.x(), (k & 2 ? 0.5 : -0.5) * size_m.y(),
                                                   (k & 4 ? 0.5 : -0.5) * size_m.z()));
  }
  // Two triangles per face, wound outward: -z, +z, -y, +y, -x, +x.
  constexpr std::array<std::array<int, 3>, 12> kFaces = {{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                                          {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                                          {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}}};
  for (const auto& f : kFaces) triangles.push_back({first + f[0], first + f[1], first + f[2]});
}

namespace {

RTCGeometry triangle_geometry(RTCDevice device, const RayBodyGeometry& g) {
  const auto n = static_cast<int>(g.vertices_B.size());
  for (std::size_t i = 0; i < g.triangles.size(); ++i) {
    for (const int k : g.triangles[i]) {
      if (k < 0 || k >= n) {
        throw std::invalid_argument("RayScene: triangle " + std::to_string(i) + " names vertex " + std::to_string(k));
      }
    }
  }
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), g.vertices_B.size()));
  for (std::size_t i = 0; i < g.vertices_B.size(); ++i) {
    for (int a = 0; a < 3; ++a) v[3 * i + static_cast<std::size_t>(a)] = static_cast<float>(g.vertices_B[i][a]);
  }
  auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), g.triangles.size()));
  for (std::size_t i = 0; i < g.triangles.size(); ++i) {
    for (std::size_t a = 0; a < 3; ++a) f[3 * i + a] = static_cast<unsigned>(g.triangles[i][a]);
  }
  return geometry;
}

RTCGeometry sphere_geometry(RTCDevice device, const RayBodyGeometry& g) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                        4 * sizeof(float), g.spheres_B.size()));
  for (std::size_t i = 0; i < g.spheres_B.size(); ++i) {
    for (int a = 0; a < 4; ++a) p[4 * i + static_cast<std::size_t>(a)] = static_cast<float>(g.spheres_B[i][a]);
  }
  return geometry;
}

}  // namespace

int RayScene::add_body(const RayBodyGeometry& g) {
  if (g.empty()) throw std::invalid_argument("RayScene: a body needs triangles or spheres");
  for (const Eigen::Vector4d& s : g.spheres_B) {
    if (!(s.w() > 0.0)) throw std::invalid_argument("RayScene: a sphere needs a radius > 0");
  }
  std::vector<RTCGeometry> parts;
  if (!g.triangles.empty()) parts.push_back(triangle_geometry(impl_->device, g));
  if (!g.spheres_B.empty()) parts.push_back(sphere_geometry(impl_->device, g));
  return impl_->add(parts);
}

int RayScene::add_triangles(const std::vector<Eigen::Vector3d>& vertices_B,
                            const std::vector<std::array<int, 3>>& triangles) {
  RayBodyGeometry g;
  g.vertices_B = vertices_B;
  g.triangles = triangles;
  return add_body(g);
}

int RayScene::add_sphere(double radius_m) {
  RayBodyGeometry g;
  g.spheres_B.emplace_back(0.0, 0.0, 0.0, radius_m);
  return add_body(g);
}

int RayScene::add_box(const Eigen::Vector3d& size_m) {
  RayBodyGeometry g;
  g.add_box(Eigen::Isometry3d::Identity(), size_m);
  return add_body(g);
}

void RayScene::set_pose(int body, const Eigen::Isometry3d& T_W_B) {
  if (body < 0 || body >= body_count()) throw std::invalid_argument("RayScene: no body " + std::to_string(body));
  impl_->bodies[static_cast<std::size_t>(body)].T_W_B = T_W_B;
  impl_->place(static_cast<unsigned>(body));
}

int RayScene::body_count() const { return static_cast<int>(impl_->bodies.size()); }

void RayScene::intersect(const Eigen::Vector3d& origin_W, std::span<const Eigen::Vector3d> directions_W,
                         double t_near, double t_far, std::span<Hit> hits) {
  if (hits.size() != directions_W.size()) throw std::invalid_argument("RayScene: one hit per ray");
  impl_->commit();
  std::vector<RTCRayHit>& rays = impl_->rays;
  rays.resize(directions_W.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    RTCRayHit& r = rays[i];
    r.ray.org_x = static_cast<float>(origin_W.x());
    r.ray.org_y = static_cast<float>(origin_W.y());
    r.ray.org_z = static_cast<float>(origin_W.z());
    r.ray.dir_x = static_cast<float>(directions_W[i].x());
    r.ray.dir_y = static_cast<float>(directions_W[i].y());
    r.ray.dir_z = static_cast<float>(directions_W[i].z());
    r.ray.tnear = static_cast<float>(t_near);
    r.ray.tfar = static_cast<float>(t_far);
    r.ray.time = 0.0F;
    r.ray.mask = ~0U;
    r.ray.id = static_cast<unsigned>(i);
    r.ray.flags = 0;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect1M(impl_->top, &context, rays.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRayHit));
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RTCRayHit& r = rays[i];
    Hit& h = hits[i];
    if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      h = Hit{};
      h.t = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    h.t = r.ray.tfar;
    h.body = static_cast<int>(r.hit.instID[0]);
    // Embree reports an instanced hit's geometric normal in the instance's object space (B).
    const Eigen::Vector3d n_B(r.hit.Ng_x, r.hit.Ng_y, r.hit.Ng_z);
    h.normal_W = (impl_->bodies[static_cast<std::size_t>(h.body)].T_W_B.linear() * n_B).normalized();
  }
}

}  // namespace griplab::engine
