#pragma once
// The postures of a grasp synergy (hand_card_spec.h SynergySpec; policies/grasp_synergy.h),
// solved on the hand's kinematics: for each grasp size g, from the pre-grasp posture's
// thumb-index distance down to the synergy's min_size_m in steps of kSynergyStep_m, the
// posture whose thumb and index fingertip sensor origins are g apart.
//
// Method: damped least squares on the one task d(q) = |p_index(q) - p_thumb(q)| = g, over the
// thumb's and the index finger's joints that the card's delta_q_grasp moves, weighted by it:
//   dq = W J^T (J W J^T + lambda^2)^-1 (g - d),  J = u^T (J_index - J_thumb),  W = diag|delta|,
// with u the unit thumb-to-index vector and J_* the 3 x n point Jacobians of the sensor origins
// from Bullet's multibody routines (articulated_hand.h), clamped to the joint limits after every
// step. Each size starts from the last one's solution, so the postures form one continuous path
// that leaves the pre-grasp along the card's closing direction. The followers copy the index
// finger's joint values (clamped to their own limits); the other fingers keep the pre-grasp.
// The table stops early at the first size the iteration cannot reach within kSynergyTolerance_m
// (a joint limit). Solved in a world of its own, the hand alone with its base fixed.
//
// The postures are servo COMMANDS: the servos are springs of stiffness kp (the card's), so
// the LEAP Hand's fingers sag under their own weight by tau_g / kp (0.3-1.1 mm of pad
// distance over the range, palm down). The distance is therefore taken where the servos hold
// the command, q = q* + tau_g(q) / kp with tau_g = sum over links of J_c^T m g at the link's
// centre of mass, for the hand palm down (base z_B up, a top grasp); the Jacobian of the task
// is taken at that held posture.

#include "engine/robot/articulated_hand.h"
#include "engine/robot/hand_card_spec.h"
#include "engine/robot/robot_description.h"

#include <Eigen/Core>

#include <vector>

namespace griplab::engine {

inline constexpr double kSynergyStep_m = 0.001;
inline constexpr double kSynergyTolerance_m = 1e-5;

struct SynergyPostures {
  std::vector<double> sizes_m;            ///< strictly increasing
  std::vector<Eigen::VectorXd> postures;  ///< per size, the servo command, the hand's joint order [rad]
  std::vector<Eigen::VectorXd> held;      ///< per size, where the servos hold it palm down [rad]
  /// The fingers the grasp presses with, as card finger indices: thumb, index, followers.
  std::vector<int> fingers;
};

/// The grasp size of `hand` as it stands: the distance between the card's thumb and index
/// fingertip sensor origins [m]. Precondition: the card has fingers named so (validate()).
[[nodiscard]] double thumb_index_distance_m(const ArticulatedHand& hand, const HandCardSpec& card);

/// Solves `synergy` of `card` (whose synergies it must be one of) on `robot`.
/// Throws std::invalid_argument when the pre-grasp's thumb-index distance is below min_size_m.
[[nodiscard]] SynergyPostures solve_grasp_synergy(const HandCardSpec& card, const RobotDescription& robot,
                                                  const SynergySpec& synergy);

}  // namespace griplab::engine
