#pragma once
// Internal to engine/ (exposes Bullet types).
//
// Bullet's sequential-impulse solver with griplab's contact model (README, "Contacts"):
//
// - Pair friction set explicitly. Before each solve every contact point of a registered pair
//   gets that pair's coefficients (contact_pair_material.h); unregistered pairs get the
//   default material. Bullet's per-body coefficients and their product rule are not used.
// - Static and kinetic friction: a contact whose bodies slide past each other faster than
//   `sliding_speed_m_s` at the start of the step uses the pair's kinetic coefficient.
// - FrictionModel::cone, the Coulomb cone. A pad pair is one patch with the limit surface
//   (contact_patch.h) (|f_t| / (mu N))^2 + (tau / (mu N r_twist))^2 <= 1, f_t and tau its
//   tangential force and twist about its centre of pressure. After every solver iteration a
//   wrench outside the surface is brought back onto it: scaled down as a whole for a patch
//   that was sticking at the start of the step; for a sliding one, its tangential part onto
//   the cone and its twist onto what the surface leaves, so that a twist the solver parks
//   between the two pads cannot take friction from the slide. The points of a patch may share
//   its friction unevenly, so it holds exactly mu N however the solver spreads the normal
//   impulse over them. Every other contact point is projected onto its own cone
//   |f_t| <= mu f_n.
// - FrictionModel::box keeps Bullet's per-direction clamp |f_1|, |f_2| <= mu f_n of each
//   point, for measuring its error (SPEC §3.2), with the same twist arm on Bullet's spinning
//   row.
//
// The rows are solved in a shuffled order (SOLVER_RANDMIZE_ORDER, from the solver's own
// seeded generator, so a trial is still deterministic): in a fixed order the Gauss-Seidel
// sweep builds up, through warm starting, a sideways couple between the two pads of a held
// object (README, "Contacts").

#include "engine/contact_pair_material.h"
#include "engine/friction_model.h"

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <Eigen/Core>

#include <vector>

namespace griplab::engine {

class ContactSolver final : public btSequentialImpulseConstraintSolver {
 public:
  ContactSolver(FrictionModel model, double sliding_speed_m_s)
      : model_(model), sliding_speed_m_s_(sliding_speed_m_s) {}

  /// The material of the pair (a, b), in either order.
  void set_pair(const btCollisionObject* a, const btCollisionObject* b,
                const ContactPairMaterial& material);
  void set_default_pair(const ContactPairMaterial& material) { default_ = material; }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int numManifolds,
                       const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debugDrawer) override;

 private:
  struct Pair {
    const btCollisionObject* a;
    const btCollisionObject* b;
    ContactPairMaterial material;
  };
  /// The rows of one pad patch in this step's solver pools.
  struct Patch {
    int first_contact = 0;   ///< its contact rows: [first_contact, first_contact + points)
    int points = 0;
    int first_friction = 0;  ///< two friction rows per point, in point order
    int spin_row = -1;       ///< Bullet's twisting row (rolling pool), or -1
    double mu = 0.0;
    const ContactPairMaterial* material = nullptr;
    /// Twist arm of the patch (contact_patch.h) at the end of the last step [m].
    double arm_m = 0.0;
    /// Body 0 slid over body 1 at the start of the step faster than sliding_speed_m_s, at
    /// the centre of pressure (translation plus twist rate x twist arm).
    bool sliding = false;
  };

  /// A patch's totals on body A (the manifold's body 0) in the current iteration: normal
  /// impulse, centre of pressure, normal, tangential impulse and twist about the normal.
  struct PatchWrench {
    double normal = 0.0;
    btVector3 centre{0, 0, 0};
    btVector3 n{0, 0, 1};
    btVector3 tangential{0, 0, 0};
    double twist = 0.0;
  };
  PatchWrench wrench_of(const Patch& patch);

  const ContactPairMaterial& material_of(const btPersistentManifold& m) const;
  double pair_coefficient(const btPersistentManifold& m, const ContactPairMaterial& material) const;
  void convert_patch(btPersistentManifold* m, const ContactPairMaterial& material, double mu,
                     const btContactSolverInfo& info);
  /// Twist arm (contact_patch.h) of the patch whose contact points are in `points_`.
  double twist_arm_m(const ContactPairMaterial& material, const btVector3& n_W,
                     const btVector3& centre_W, double normal_N);
  void project_patch(const Patch& patch);
  /// Sets the patch's friction to a tangential impulse and a twist (on body A, about the
  /// normal at `centre`), given its total normal impulse.
  void set_patch_friction(const Patch& patch, const btVector3& tangential, double twist,
                          const btVector3& centre, double normal);
  /// Point i of a patch, and its friction impulse on body A (world).
  const btManifoldPoint& contact_point(const Patch& patch, int i) const;
  btVector3 friction_impulse(const Patch& patch, int i) const;
  void project_point_cones();
  void apply_impulse(btSolverConstraint& row, btScalar delta);

  FrictionModel model_;
  double sliding_speed_m_s_;
  ContactPairMaterial default_;
  std::vector<Pair> pairs_;
  std::vector<Patch> patches_;          ///< this step's patches
  std::vector<char> friction_in_patch_; ///< per friction row: belongs to a patch
  std::vector<btVector3> points_;           ///< scratch: a patch's contact points, world
  std::vector<Eigen::Vector2d> points_2d_;  ///< scratch: the same in the patch plane
};

}  // namespace griplab::engine
