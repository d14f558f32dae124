#pragma once
// Pre-grasps for the parallel jaw (pinch_scene.h) from a visible object (visible_object.h):
// antipodal pairs across the object, with the hand level, scored, and the best one whose pads
// keep a margin from the table and the object (pregrasp_clearance.h).
//
// Candidates: the closing axis d horizontal at `directions` angles over a half turn (the jaw
// is symmetric), at each of `lifts_m` above the estimated centre of mass. At a height h the
// pads meet the object's points within half a pad height of h (the slice): the contacts are
// the slice's extremes along d, the opening is the slice's width along d plus twice the scene's
// hand clearance, and the jaw's centre is midway between them, at the middle of the slice's
// extent across d. A completed estimate (seen from one side) opens the jaw by a further
// kHiddenSideAllowance_m on each side: its hidden back is a guess, and the estimated centres of
// the shared YCB scans were up to 10.5 mm from the true ones (11 mm short on the far side of
// the strawberry), more than the 10 mm clearance and 5 mm margin leave. A slice wider than the
// jaw's opening is dropped.
//
// Score, larger is better:
//   antipodal  the smaller of -n_lo . d and n_hi . d, n_lo and n_hi the mean estimated normal
//              of the points within `kContactBand_m` of each extreme (and within half a pad
//              width of the centre across d); 0 where no normal is known there,
//   centre     - com_weight * (distance of the closing axis from the estimated centre of mass)
//              / the jaw's largest opening.
// Checked best first: the first whose pads clear table and object by more than margin_m is
// the prediction.

#include "engine/grasp/prediction_steps.h"
#include "engine/grasp/grasp_search_settings.h"
#include "engine/grasp/pregrasp_clearance.h"
#include "engine/grasp/visible_object.h"
#include "engine/hand_spec.h"
#include "engine/pinch_scene.h"

#include <optional>
#include <string>
#include <vector>

namespace griplab::engine {

/// Points within this of a slice's extreme along the closing axis count as its contact.
inline constexpr double kContactBand_m = 0.003;
/// Further opening on each side for an estimate whose back is a guess (header).
inline constexpr double kHiddenSideAllowance_m = 0.01;

/// The jaw's pads as the prediction sees them (pinch_scene.h: pad boxes, thickness along x_H,
/// width along y_H, height along z_H, surfaces at +-opening/2).
struct JawGeometry {
  double pad_width_m = 0.024;
  double pad_height_m = 0.024;
  double pad_thickness_m = 0.004;
  double max_opening_m = 0.14;
  double clearance_m = 0.01;  ///< added to each side of the object's width (scene.hand_clearance_m)

  [[nodiscard]] static JawGeometry of(const HandSpec& hand, double clearance_m);
  /// Each pad's hull points at `opening_m`, hand frame H.
  [[nodiscard]] std::vector<std::vector<Eigen::Vector3d>> pads_H(double opening_m) const;
};

struct PinchCandidate {
  PinchPregrasp pregrasp;
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX();
  double width_m = 0.0;
  double antipodal = 0.0;
  double lift_m = 0.0;
  double score = 0.0;
};

/// Every candidate whose slice fits the jaw, best first (ties keep generation order).
[[nodiscard]] std::vector<PinchCandidate> pinch_candidates(const VisibleObject& object, const JawGeometry& jaw,
                                                           const GraspSearchSettings& settings);

using PinchPrediction = GraspChoice<PinchCandidate>;

/// `clearance` holds the table and the object; its links are replaced by each candidate's pads.
[[nodiscard]] PinchPrediction predict_pinch_grasp(const VisibleObject& object, const JawGeometry& jaw,
                                                  PregraspClearance& clearance, const GraspSearchSettings& settings);

}  // namespace griplab::engine
