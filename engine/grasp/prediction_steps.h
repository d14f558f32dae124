#pragma once
// The steps every grasp prediction shares (hand_pregrasp.h, pinch_pregrasp.h): the object
// estimate from a view or from the whole surface, and at the end candidates checked best first,
// the first clear of table and object chosen, and why none was when none is.

#include "engine/grasp/camera_view.h"
#include "engine/grasp/visible_object.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace griplab::engine {

/// The estimate a prediction works from: `points_W` (with `normals_W`, or none) as `camera`
/// saw them, or the whole surface (`whole`: the oracle, its true centre of mass `com_W`).
/// Fills `out.object` and `out.visible_points`; without an estimate sets `out.no_grasp_reason`
/// and returns false.
template <class Result>
[[nodiscard]] bool estimate_object(std::span<const Eigen::Vector3d> points_W, std::span<const Eigen::Vector3d> normals_W,
                                   const CameraView& camera, bool whole, const Eigen::Vector3d& com_W, Result& out) {
  VisibleObjectEstimate e = whole ? estimate_visible_object(points_W, 0.0, std::nullopt, 0.0, normals_W)
                                  : estimate_visible_object(points_W, 0.0, camera.eye_W(), camera.edge_allowance_m(),
                                                            normals_W);
  if (!e.object) {
    out.no_grasp_reason = e.problem;
    return false;
  }
  out.object = std::move(*e.object);
  if (whole) out.object.com_estimate_W = com_W;
  out.visible_points = out.object.points_used;
  return true;
}

template <class Candidate>
struct GraspChoice {
  std::optional<Candidate> chosen;
  std::string no_grasp_reason;  ///< why nothing was chosen ("" with a choice)
  int candidates = 0;           ///< generated (and fitting the hand)
  int checked = 0;              ///< collision-checked before the choice
};

/// The first of `candidates` (best first) for which `clear(candidate)` holds; with none, the
/// reason names their number and `margin_m`. `candidates` must not be empty.
template <class Candidate, class Clear>
[[nodiscard]] GraspChoice<Candidate> first_clear(const std::vector<Candidate>& candidates, double margin_m,
                                                 Clear clear) {
  GraspChoice<Candidate> choice;
  choice.candidates = static_cast<int>(candidates.size());
  for (const Candidate& c : candidates) {
    ++choice.checked;
    if (clear(c)) {
      choice.chosen = c;
      return choice;
    }
  }
  std::ostringstream why;
  why << "every one of the " << choice.candidates << " candidate pre-grasps comes within " << 1e3 * margin_m
      << " mm of the table or the object";
  choice.no_grasp_reason = why.str();
  return choice;
}

/// Copies a choice's counts, candidate and reason into a prediction's result.
template <class Candidate, class Result>
void record_choice(const GraspChoice<Candidate>& choice, Result& result) {
  result.candidates = choice.candidates;
  result.checked = choice.checked;
  result.no_grasp_reason = choice.no_grasp_reason;
  if (choice.chosen) result.chosen = *choice.chosen;
}

}  // namespace griplab::engine
