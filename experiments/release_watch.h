#pragma once
// When a hand policy let go, against when the object met its support or its receiver
// (issue "tactile synergy": syn_pick_place, syn_handover), and the measures that follow
// (TrialMetrics::measures, in kPlaceMeasureKeys and kHandoverMeasureKeys order). Times are
// simulated seconds since the start of the trial.
//
// Place (protocol.place_s > 0):
//   support_contact_s  from the start of the place phase to the first step the table pushes
//                      the object with more than protocol.contact_threshold_N; NaN if never
//   release_delay_s    from that contact to RELEASE; NaN without either (negative: released
//                      before the support took the object, a false release)
//   false_release      1 when RELEASE fired before the support contact (in any phase), else 0
//   fingers_free       1 when no fingertip touches the object at the end of the trial
// Handover (protocol.receiver_weights > 0):
//   pull_angle_deg     the pull's angle from gravity
//   pull_weights       its size in object weights
//   pull_released      1 when RELEASE fired after the pull started, else 0
//   release_after_pull_s  from the start of the pull to RELEASE; NaN without one

#include <limits>
#include <string>
#include <vector>

namespace griplab::experiments {

inline const std::vector<std::string> kPlaceMeasureKeys = {"support_contact_s", "release_delay_s", "false_release",
                                                           "fingers_free"};
inline const std::vector<std::string> kHandoverMeasureKeys = {"pull_angle_deg", "pull_weights", "pull_released",
                                                              "release_after_pull_s"};

class ReleaseWatch {
 public:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  void place_started(double t_s) { place_s_ = t_s; }
  void pull_started(double t_s) { pull_s_ = t_s; }
  /// The table's push on the object during the place phase, once per step.
  void support(double t_s, double table_force_N, double threshold_N) {
    if (!(place_s_ >= 0.0) || support_s_ >= 0.0 || !(table_force_N > threshold_N)) return;
    support_s_ = t_s;
  }
  /// The policy's stage after an update: `releasing` or not.
  void stage(double t_s, bool releasing) {
    if (releasing && !(release_s_ >= 0.0)) release_s_ = t_s;
  }
  [[nodiscard]] bool released() const { return release_s_ >= 0.0; }

  [[nodiscard]] std::vector<double> place_measures(bool fingers_free) const {
    const bool early = released() && !(support_s_ >= 0.0 && release_s_ >= support_s_);
    return {support_s_ >= 0.0 ? support_s_ - place_s_ : kNaN,
            released() && support_s_ >= 0.0 ? release_s_ - support_s_ : kNaN, early ? 1.0 : 0.0,
            fingers_free ? 1.0 : 0.0};
  }
  [[nodiscard]] std::vector<double> handover_measures(double angle_deg, double weights) const {
    const bool after = pull_s_ >= 0.0 && released() && release_s_ >= pull_s_;
    return {angle_deg, weights, after ? 1.0 : 0.0, after ? release_s_ - pull_s_ : kNaN};
  }

 private:
  double place_s_ = -1.0;
  double pull_s_ = -1.0;
  double support_s_ = -1.0;
  double release_s_ = -1.0;
};

}  // namespace griplab::experiments
