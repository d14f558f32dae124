#include "engine/robot/multibody_builder.h"

#include "engine/robot/bullet_convert.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <Eigen/Eigenvalues>

namespace griplab::engine {
namespace {

using bt::to_bt;

struct MassFrame {
  Eigen::Isometry3d T_L_K = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_kgm2 = Eigen::Vector3d::Zero();
};

/// The link's principal centre-of-mass frame K in L and its principal moments.
MassFrame mass_frame(const LinkDescription& l) {
  MassFrame out;
  out.T_L_K.translation() = l.T_L_I.translation();
  out.T_L_K.linear() = l.T_L_I.linear();
  if (l.mass_kg <= 0.0) return out;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(l.I_I_kgm2);
  Eigen::Matrix3d R_I_K = eig.eigenvectors();
  if (R_I_K.determinant() < 0.0) R_I_K.col(2) *= -1.0;
  out.T_L_K.linear() = l.T_L_I.linear() * R_I_K;
  out.principal_kgm2 = eig.eigenvalues();
  return out;
}

std::unique_ptr<btCollisionShape> element_shape(const CollisionElement& e, double margin_m) {
  std::unique_ptr<btCollisionShape> s;
  switch (e.kind) {
    case CollisionKind::box:
      s = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(0.5 * e.box_size_m)));
      break;
    case CollisionKind::sphere:
      return std::make_unique<btSphereShape>(e.radius_m);  // its margin is its radius
    case CollisionKind::cylinder:
      s = std::make_unique<btCylinderShapeZ>(btVector3(e.radius_m, e.radius_m, 0.5 * e.length_m));
      break;
    case CollisionKind::mesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3d& p : e.hull_points_C) hull->addPoint(to_bt(p), false);
      hull->recalcLocalAabb();
      hull->initializePolyhedralFeatures();
      s = std::move(hull);
      break;
    }
  }
  s->setMargin(margin_m);
  return s;
}

/// The link's collider with its compound shape (or an inert sphere when it has no elements).
void add_collider(BuiltMultibody& out, const LinkDescription& l, int link, double margin_m,
                  double mu) {
  auto collider = std::make_unique<LinkCollider>(out.body.get(), bullet_link(link));
  const Eigen::Isometry3d T_K_L = out.T_L_K[static_cast<std::size_t>(link)].inverse();
  if (l.collisions.empty()) {
    out.shapes.push_back(std::make_unique<btSphereShape>(1e-3));
    collider->setCollisionShape(out.shapes.back().get());
  } else {
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    for (const CollisionElement& e : l.collisions) {
      out.shapes.push_back(element_shape(e, margin_m));
      compound->addChildShape(to_bt(T_K_L * e.T_L_C), out.shapes.back().get());
    }
    collider->setCollisionShape(compound.get());
    out.shapes.push_back(std::move(compound));
  }
  collider->setFriction(mu);
  collider->setActivationState(DISABLE_DEACTIVATION);
  out.collides.push_back(!l.collisions.empty());
  out.colliders.push_back(std::move(collider));
}

void setup_link(const RobotDescription& robot, const std::vector<MassFrame>& frames, int link,
                btMultiBody& body) {
  const JointDescription& j = robot.joints[static_cast<std::size_t>(link - 1)];
  const int parent = robot.link_index(j.parent_link);
  const LinkDescription& l = robot.links[static_cast<std::size_t>(link)];
  const Eigen::Isometry3d& T_Lp_Kp = frames[static_cast<std::size_t>(parent)].T_L_K;
  const Eigen::Isometry3d& T_C_Kc = frames[static_cast<std::size_t>(link)].T_L_K;
  const Eigen::Matrix3d R_Kp_Kc = T_Lp_Kp.linear().transpose() * j.T_P_J.linear() * T_C_Kc.linear();
  const btQuaternion rot_parent_to_this = bt::to_bt_quaternion(R_Kp_Kc.transpose());
  const Eigen::Vector3d pivot_Kp =
      T_Lp_Kp.linear().transpose() * (j.T_P_J.translation() - T_Lp_Kp.translation());
  const Eigen::Vector3d com_Kc = T_C_Kc.linear().transpose() * T_C_Kc.translation();
  const btVector3 axis_Kc = to_bt(Eigen::Vector3d(T_C_Kc.linear().transpose() * j.axis_J));
  const btVector3 inertia = to_bt(frames[static_cast<std::size_t>(link)].principal_kgm2);
  const int b = bullet_link(link);
  const int bp = bullet_link(parent);
  switch (j.kind) {
    case JointKind::revolute:
    case JointKind::continuous:
      body.setupRevolute(b, l.mass_kg, inertia, bp, rot_parent_to_this, axis_Kc, to_bt(pivot_Kp),
                         to_bt(com_Kc), /*disableParentCollision=*/true);
      break;
    case JointKind::prismatic:
      body.setupPrismatic(b, l.mass_kg, inertia, bp, rot_parent_to_this, axis_Kc, to_bt(pivot_Kp),
                          to_bt(com_Kc), /*disableParentCollision=*/true);
      break;
    case JointKind::fixed:
      body.setupFixed(b, l.mass_kg, inertia, bp, rot_parent_to_this, to_bt(pivot_Kp),
                      to_bt(com_Kc));
      break;
  }
}

}  // namespace

BuiltMultibody build_multibody(const RobotDescription& robot, const Eigen::Isometry3d& T_W_L0,
                               double margin_m, double mu) {
  BuiltMultibody out;
  std::vector<MassFrame> frames;
  for (const LinkDescription& l : robot.links) {
    frames.push_back(mass_frame(l));
    out.T_L_K.push_back(frames.back().T_L_K);
  }
  const int n_links = static_cast<int>(robot.links.size()) - 1;
  out.body = std::make_unique<btMultiBody>(n_links, robot.links[0].mass_kg,
                                           to_bt(frames[0].principal_kgm2),
                                           /*fixedBase=*/false, /*canSleep=*/false);
  for (int link = 1; link <= n_links; ++link) setup_link(robot, frames, link, *out.body);
  btMultiBody& body = *out.body;
  body.finalizeMultiDof();
  body.setBaseWorldTransform(to_bt(T_W_L0 * out.T_L_K[0]));
  body.setLinearDamping(0.0);  // Bullet's default 0.04 is a drag on every link
  body.setAngularDamping(0.0);
  body.setMaxCoordinateVelocity(1e6);  // no clamp of joint speeds (Bullet's default: 100)
  body.setHasSelfCollision(true);
  for (int link = 0; link <= n_links; ++link) {
    add_collider(out, robot.links[static_cast<std::size_t>(link)], link, margin_m, mu);
    if (link == 0) {
      body.setBaseCollider(out.colliders.back().get());
    } else {
      body.getLink(bullet_link(link)).m_collider = out.colliders.back().get();
    }
  }
  return out;
}

}  // namespace griplab::engine
