#pragma once
// TacDexGrasp's transport-stage hand control (Algorithm 1, lines 10-14,
// `../shared/papers/tacdexgrasp.txt`), once per period:
//
//   n^t, f^t_current <- ReadTactile()            the fingertips in touch (normal >= threshold)
//   mu^t, G^t        <- Update(...)              Eq. 5 and its windows (grasp_state_estimator.h)
//   f^t_target       <- QP(n^t, mu^t, G^t, f^{t-1}_target)      Eqs. 2-4 (contact_force_qp.h)
//   q_control        <- ContactForceController(f_current, f_target)   Eq. 6
//
// Eq. 6 tracks the normal force: each finger's error is (n . f_target - normal_N) n. The paper
// says why (Section 2.1): "the tangential contact force acts like a passive effect of the
// normal contact force, which is not directly controllable. We can only use a PID controller
// to track the target normal force." The QP's tangential targets matter through the cone and
// the balance they make the normal targets satisfy.
//
// Contact frames from the sensors (observation.h, contact_frame_W): n is the measured contact
// normal (from the sensor into the object; z_T on a flat face, tilted where a rounded tip
// touches with its side), d the sensor's x_T in the tangent plane, c = n x d. A reading (the
// force on the sensor) becomes the finger's force on the object, -f_W(), in that frame. Eq. 4's
// tactile bound is its tangential part over mu^t (policy.tactile_lower_bound = 0 drops it:
// Eqs. 1-3 only).
// policy.estimate = 0 keeps mu = mu_init and G = G_init along +z (no estimation). f^{t-1} of a
// finger that was in touch is its last target turned into its present contact frame; of a
// finger that just touched, its reading. Fingers out of touch drop out of the QP and the
// controller. At most kMaxQpContacts fingers. policy.posture_reference = 1 replaces Eq. 6's
// measured q by the posture at start(): a variant, not the paper's law, for the positional
// stiffness that the law as printed lacks (README, "TacDexGrasp on the LEAP Hand").

#include "policies/contact_force_controller.h"
#include "policies/contact_force_qp.h"
#include "policies/grasp_state_estimator.h"
#include "policies/hand_policy.h"
#include "policies/param_fields.h"

#include <array>
#include <string_view>
#include <vector>

namespace griplab::policies {

struct TacDexGraspParams {
  static constexpr std::string_view kKeyPrefix = "policy.";

  double period_s = 0.005;          ///< control period [s]
  double beta_smooth = 0.5;         ///< beta1 of Eq. 2 [1]
  double beta_penalty = 0.01;       ///< beta2 of Eq. 2 [1]
  double normal_max_N = 10.0;       ///< gamma [N]
  double facets = 8.0;              ///< friction pyramid facets, an integer in [3, 64]
  double mu_init = 0.5;             ///< [1]
  double mu_min = 0.2;              ///< floor of the estimated mu [1]
  double mu_max = 1.5;              ///< ceiling of the estimated mu [1]
  double ratio_min_normal_N = 0.1;  ///< contacts pressing less do not enter mu's estimate [N]
  double G_init_N = 1.0;            ///< |G| before the first estimate, along +z [N]: a 100 g weight
  double mu_window = 100.0;         ///< samples in mu's maximum window, an integer >= 1 (0.5 s)
  double G_window = 100.0;          ///< samples in G's average window, an integer >= 1 (0.5 s)
  // Gains from the loop's model: a position servo of stiffness K turns a command offset
  // kp J^T e into a fingertip force change of about K kp e, whatever the finger's lever. With
  // the LEAP card's K = 3 N m/rad, kp = 0.1 is a proportional loop gain of 0.3, and ki = 10 an
  // integral time constant 1/(K ki) = 33 ms (0.15 of the error per 5 ms period).
  double kp = 0.1;                  ///< Eq. 6 [rad/(N m)]
  double ki = 10.0;                 ///< Eq. 6 [rad/(N m s)]
  double kd = 0.0;                  ///< Eq. 6 [rad s/(N m)]
  double contact_threshold_N = 0.02;  ///< a fingertip is in touch at this normal force [N]
  double tactile_lower_bound = 1.0;   ///< Eq. 4 on (1) or off (0)
  double estimate = 1.0;              ///< estimate mu and G (1) or keep mu_init, G_init (0)
  /// Eq. 6's reference: 0 = the measured q, as printed (the servos then hold forces, not a
  /// posture); 1 = the joint positions when the policy started (the servos' stiffness holds
  /// that posture, the PID adds the force correction).
  double posture_reference = 0.0;

  static constexpr auto fields() {
    using P = TacDexGraspParams;
    return std::array{
        ParamField<P>{"period_s", &P::period_s, "s", "control period", ValidRange::positive()},
        ParamField<P>{"beta_smooth", &P::beta_smooth, "1", "beta1: weight of the change from the last targets",
                      ValidRange::non_negative()},
        ParamField<P>{"beta_penalty", &P::beta_penalty, "1", "beta2: weight of the targets' size",
                      ValidRange::non_negative()},
        ParamField<P>{"normal_max_N", &P::normal_max_N, "N", "gamma: the largest normal target",
                      ValidRange::positive()},
        ParamField<P>{"facets", &P::facets, "1", "facets of each friction pyramid (integer, 3-64)",
                      ValidRange{3.0, true, 64.0, true}},
        ParamField<P>{"mu_init", &P::mu_init, "1", "friction coefficient before the first estimate",
                      ValidRange::positive()},
        ParamField<P>{"mu_min", &P::mu_min, "1", "floor of the estimated friction coefficient",
                      ValidRange::positive()},
        ParamField<P>{"mu_max", &P::mu_max, "1", "ceiling of the estimated friction coefficient",
                      ValidRange::positive()},
        ParamField<P>{"ratio_min_normal_N", &P::ratio_min_normal_N, "N",
                      "contacts pressing less do not enter the friction estimate", ValidRange::non_negative()},
        ParamField<P>{"G_init_N", &P::G_init_N, "N", "load before the first estimate, along +z",
                      ValidRange::non_negative()},
        ParamField<P>{"mu_window", &P::mu_window, "1", "samples of mu's maximum window (integer)",
                      ValidRange{1.0, true, 100000.0, true}},
        ParamField<P>{"G_window", &P::G_window, "1", "samples of G's average window (integer)",
                      ValidRange{1.0, true, 100000.0, true}},
        ParamField<P>{"kp", &P::kp, "rad/(N m)", "Eq. 6 proportional gain", ValidRange::non_negative()},
        ParamField<P>{"ki", &P::ki, "rad/(N m s)", "Eq. 6 integral gain", ValidRange::non_negative()},
        ParamField<P>{"kd", &P::kd, "rad s/(N m)", "Eq. 6 derivative gain", ValidRange::non_negative()},
        ParamField<P>{"contact_threshold_N", &P::contact_threshold_N, "N",
                      "normal force at which a fingertip is in touch", ValidRange::positive()},
        ParamField<P>{"tactile_lower_bound", &P::tactile_lower_bound, "1", "Eq. 4's bound: 1 on, 0 off",
                      ValidRange{0.0, true, 1.0, true}},
        ParamField<P>{"posture_reference", &P::posture_reference, "1",
                      "Eq. 6 from the measured q (0, as printed) or from the posture at the start (1)",
                      ValidRange{0.0, true, 1.0, true}},
        ParamField<P>{"estimate", &P::estimate, "1", "1: estimate mu and G (Eq. 5); 0: keep the initial values",
                      ValidRange{0.0, true, 1.0, true}},
    };
  }

  /// Every bad field as "policy.<key> = <value>: must be ..."; empty when valid.
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// The contact frame of a reading, world axes: columns n (into the object), d, c (header).
[[nodiscard]] Eigen::Matrix3d contact_frame_W(const TactileObservation& reading);

/// What the last update decided, for traces and tests.
struct TacDexGraspStep {
  bool updated = false;  ///< an update has run since start()
  int fingers_in_touch = 0;
  double mu = 0.0;
  Eigen::Vector3d G_W = Eigen::Vector3d::Zero();
  QpStatus qp_status = QpStatus::solved;
  std::vector<Eigen::Vector3d> target_W;  ///< per sensor, on the object; zero out of touch [N]
  /// Per sensor, Eq. 4's floor on the normal target, |f_t| / mu^t; zero out of touch or with
  /// the bound off [N]. With mu^t estimated from the same readings (Eq. 5: the largest ratio,
  /// windowed) it never exceeds the finger's measured normal force, |f_t| / mu^t <= f_n, for
  /// a finger that enters the estimate (pressing at least ratio_min_normal_N) at a ratio
  /// below mu_max.
  std::vector<double> normal_min_N;
};

class TacDexGrasp final : public HandPolicy {
 public:
  using Params = TacDexGraspParams;
  static constexpr std::string_view kName = "tacdexgrasp";
  static constexpr std::string_view kDescription =
      "TacDexGrasp: QP over the fingertip forces with tactile bounds, tracked by a joint PID (Eqs. 2-6)";

  /// Throws std::invalid_argument listing every bad parameter; `joints` >= 1, `sensors` >= 1.
  TacDexGrasp(const Params& params, int joints, int sensors);

  void start(const Eigen::VectorXd& q, const Eigen::VectorXd& q_command) override;
  const Eigen::VectorXd& update(const HandObservation& observation) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& target_forces_W() const override { return step_.target_W; }
  [[nodiscard]] GraspEstimate estimate() const override;
  void reset() override;
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] const TacDexGraspStep& last_step() const { return step_; }

 private:
  void read_contacts(const HandObservation& observation);
  void solve_targets();
  void check_observation(const HandObservation& observation) const;

  Params params_;
  int joints_;
  GraspStateEstimator estimator_;
  ContactForceQp qp_;
  ContactForceController controller_;
  // Per update, sized once: the fingers in touch (sensor index, frame, reading).
  std::vector<int> touching_;
  std::vector<MeasuredContact> measured_;
  std::vector<Eigen::Matrix3d> R_WC_;
  std::vector<QpContact> qp_contacts_;
  std::vector<FingerForceError> errors_;
  std::vector<bool> had_target_;  // per sensor: in touch at the last update
  TacDexGraspStep step_;
  Eigen::VectorXd q_command_;
  Eigen::VectorXd q_start_;
};

}  // namespace griplab::policies
