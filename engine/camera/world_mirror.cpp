#include "engine/camera/world_mirror.h"

#include "engine/camera/shape_surface.h"
#include "engine/robot/bullet_convert.h"
#include "engine/robot/multibody_world_internal.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace griplab::engine {
namespace {

using bt::to_eigen;

const btCollisionObject& collision_object(const MultibodyWorld& world, BodyId body) {
  const MultibodyWorld::Impl& w = world.internals();
  const auto id = static_cast<std::size_t>(body.value);
  if (body.value < 0 || id >= w.bodies.size() || w.bodies[id] == nullptr) {
    throw std::invalid_argument("WorldMirror: no body " + std::to_string(body.value) + " in the world");
  }
  return *w.bodies[id];
}

}  // namespace

WorldMirror::WorldMirror(const MultibodyWorld& world) : WorldMirror(world, {}) {}

WorldMirror::WorldMirror(const MultibodyWorld& world, std::span<const BodyId> leave_out) : world_(world) {
  const MultibodyWorld::Impl& w = world.internals();
  for (std::size_t id = 0; id < w.bodies.size(); ++id) {
    const BodyId body{static_cast<int>(id)};
    if (w.bodies[id] == nullptr || std::find(leave_out.begin(), leave_out.end(), body) != leave_out.end()) continue;
    const int ray = scene_.add_body(collision_surface(world, body));
    scene_.set_pose(ray, collision_pose_W(world, body));
    bodies_.push_back(body);
  }
}

void WorldMirror::update() {
  const MultibodyWorld::Impl& w = world_.internals();
  for (std::size_t ray = 0; ray < bodies_.size(); ++ray) {
    const btCollisionObject* object = w.bodies[static_cast<std::size_t>(bodies_[ray].value)];
    if (object != nullptr) scene_.set_pose(static_cast<int>(ray), to_eigen(object->getWorldTransform()));
  }
}

BodyId WorldMirror::body_of(int ray_body) const {
  if (ray_body < 0 || ray_body >= static_cast<int>(bodies_.size())) return BodyId{};
  return bodies_[static_cast<std::size_t>(ray_body)];
}

int WorldMirror::ray_body_of(BodyId body) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i] == body) return static_cast<int>(i);
  }
  return RayScene::kNoBody;
}

RayBodyGeometry collision_surface(const MultibodyWorld& world, BodyId body) {
  RayBodyGeometry g;
  append_shape_surface(*collision_object(world, body).getCollisionShape(), Eigen::Isometry3d::Identity(), g);
  return g;
}

Eigen::Isometry3d collision_pose_W(const MultibodyWorld& world, BodyId body) {
  return to_eigen(collision_object(world, body).getWorldTransform());
}

}  // namespace griplab::engine
