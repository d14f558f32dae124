#pragma once
// Pre-grasps for a multi-fingered hand from a visible object (visible_object.h): palm poses in
// which the thumb opposes the other fingers across the object, scored, and the best one that
// keeps a margin from the table and the object (pregrasp_clearance.h). TacDexGrasp Algorithm 1's
// prediction stage; the squeeze that follows uses the hand card's delta_q_grasp.
//
// Candidates, in the footprint frame F of the estimate: the grasp axis (thumb to fingers)
// horizontal at `directions` angles over a full turn (each direction and its reverse: the thumb
// on either side), the hand turned about that axis by each of `tilts_rad` from palm-down
// (approach directions), and the grasp centre (midway between the thumb's and the other
// fingers' sensors at the pre-grasp posture) on the vertical through F's origin at each of
// `lifts_m` above the estimated centre of mass (stand-offs).
//
// Score, larger is better:
//   antipodal  1 - w / opening, w the object's width along the grasp axis; a candidate whose
//              w + 2 margin does not fit the hand's pre-grasp opening is dropped,
//   centre     - com_weight * (distance of the grasp axis from the estimated centre of mass) / opening,
//   approach   - tilt_weight * |tilt| / 0.35 rad.
// The grasp centre is always over F's origin, the centre of the visible footprint, so the
// centring on the visible points is fixed by construction. Candidates are checked best first;
// the first one clear of table and object by more than `margin_m` is the prediction, which is
// what dropping every colliding candidate and taking the best of the rest gives.

#include "engine/grasp/prediction_steps.h"
#include "engine/grasp/grasp_search_settings.h"
#include "engine/grasp/pregrasp_clearance.h"
#include "engine/grasp/visible_object.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

/// The hand at its pre-grasp posture as the prediction sees it, palm frame B.
struct HandPregraspGeometry {
  Eigen::Vector3d centre_B = Eigen::Vector3d::Zero();  ///< grasp centre
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitX();   ///< thumb sensor to the others' mean [m]
  Eigen::Vector3d back_B = Eigen::Vector3d::UnitZ();   ///< the palm's back: up in a top grasp
};

struct PalmCandidate {
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX();  ///< unit grasp axis, thumb to fingers
  double width_m = 0.0;
  double tilt_rad = 0.0;
  double lift_m = 0.0;
  double score = 0.0;
};

/// Every candidate that fits the opening, best first (ties keep generation order).
[[nodiscard]] std::vector<PalmCandidate> palm_candidates(const VisibleObject& object, const HandPregraspGeometry& hand,
                                                         const GraspSearchSettings& settings);

using PalmPrediction = GraspChoice<PalmCandidate>;

[[nodiscard]] PalmPrediction predict_palm_grasp(const VisibleObject& object, const HandPregraspGeometry& hand,
                                                const PregraspClearance& clearance,
                                                const GraspSearchSettings& settings);

}  // namespace griplab::engine
