#pragma once
// Slip of the object in the hand: its largest displacement in the hand frame H since the lift
// started and since the hold started [m], from the object's position in H after every step.

#include <Eigen/Core>

#include <algorithm>
#include <optional>

namespace griplab::experiments {

class SlipTracker final {
 public:
  /// `p_H`: the object's centre of mass in the hand frame after this step; `lifted`: the lift
  /// or the hold is under way; `holding`: the hold is.
  void update(bool lifted, bool holding, const Eigen::Vector3d& p_H) {
    if (lifted) {
      if (!p_lift_H_) p_lift_H_ = p_H;
      since_lift_m_ = std::max(since_lift_m_, (p_H - *p_lift_H_).norm());
    }
    if (holding) {
      if (!p_hold_H_) p_hold_H_ = p_H;
      since_hold_m_ = std::max(since_hold_m_, (p_H - *p_hold_H_).norm());
    }
  }
  [[nodiscard]] double since_lift_m() const { return since_lift_m_; }
  [[nodiscard]] double since_hold_m() const { return since_hold_m_; }

 private:
  std::optional<Eigen::Vector3d> p_lift_H_;
  std::optional<Eigen::Vector3d> p_hold_H_;
  double since_lift_m_ = 0.0;
  double since_hold_m_ = 0.0;
};

}  // namespace griplab::experiments
