#pragma once
// The tactile synergy grasp/release controller (Dimou et al. 2022,
// `../shared/papers/tactile_synergy_grasp_release.txt`): one grasp size g commands the whole
// hand through a grasp synergy (grasp_synergy.h), and the fingertip forces steer g, once per
// period:
//
//   f_n   the mean normal force over the grasp type's sensors [N]
//   F     the net force on the type's sensors, the sum of their readings in world axes (each
//         rotated by its sensor's measured pose) [N]: the load the grasp carries
//   f_t   the load per sensor, |F without its upward (world +z) part| / (number of sensors) [N]
//   f_n^des = G f_t + f_n^offset,  f_n^low = f_n^des,  f_n^high = f_n^des + w_thr
//
// States (stage() in brackets):
//   CLOSE    [closing]   g falls at close_speed_m_s until a sensor of the type reads contact;
//                        then GRASP's law, still [closing] until the thumb and one more sensor
//                        touch with f_n >= f_n^low: then [grasping]
//   GRASP    [grasping]  the band law below
//   RELEASE  [releasing] g(n+1) = g(n) + K f_n (the paper's release law), until no sensor of
//                        the type reads contact; then g stays
//
// The band law. As printed, g(n+1) = g(n) + K (1[df_low > 0] df_low - 1[df_high > 0] df_high)
// with df_low = f_n^low - f_n and df_high = f_n^high - f_n. With K > 0 that opens the hand (g
// grows) when the force is too low, against the paper's own text ("the grasp size decreases in
// order to apply greater force") and against its release law, which opens with K > 0; and
// df_high as defined is positive when the force is BELOW the high threshold, though the text
// says "when the applied force is above" it. Implemented is the band the text describes, with
// K > 0 the same gain as the release law:
//   f_n < f_n^low             g(n+1) = g(n) - K (f_n^low - f_n)     close
//   f_n^low <= f_n <= f_n^high  g(n+1) = g(n)                      hold
//   f_n > f_n^high            g(n+1) = g(n) + K (f_n - f_n^high)    open
//
// RELEASE fires (from GRASP) when the angle between F and gravity (world -z) exceeds 90 deg +
// release_margin_deg, |F| is at least release_min_N, and the grasp has carried a load: since
// the arm began to lift (HandObservation::carrying) F has pointed along gravity with at least
// release_min_N. Both conditions, the load that arms and the force against gravity that
// releases, must hold at every update for confirm_s. The readings are the forces the object
// exerts on the sensors, so a held object's weight points along gravity, and a support surface
// (or a hand pulling the object upwards) turns F against gravity once it takes more than the
// whole weight.
//
// Where this departs from the paper, and why (each seen in syn_pick_place traces on the LEAP
// Hand, README "Tactile synergy controller and the league"):
//   - The paper compares "the net tangential force" with gravity and sets f_n^des from "the
//     tangential force". Taken as each contact's part perpendicular to its own normal, that
//     is the load only where the contact normals oppose each other. The LEAP's thumb and index
//     pads do not (their normals' dot product is -0.67 at 33 mm), so the normal forces left a
//     "tangential" residue that grew with the grip and fed f_n^des until the hand closed to its
//     smallest size on an egg. F, the whole net force, is the carried load for any normals.
//   - Its upward part is dropped from f_t: a force pushing the fingers up is a support (or a
//     receiver) taking the object, which needs no grip; kept, it tightened the grasp while the
//     place phase pressed the object onto the table, just before RELEASE.
//   - Stage 1, the grasp on the table, regulates to "only the offset", as the paper says of
//     it: before the arm lifts, f_n^des = f_n^offset. On the table the curling fingers press
//     the object into it; the table's reaction on the fingers grows with the grip, and in the
//     threshold from the start it ran ahead of the force (the grasp never settled).
//   - Arming (above): on the table the force on the fingers points up before any lift, which
//     released the grasp during its own squeeze; and the lift's first updates, while the
//     fingers take the object from the table, turned F up and down within 10-20 ms.
//   - The numbers of the parameters (the paper gives none; defaults and reasons beside each
//     field), and the synergy from inverse kinematics instead of a CVAE.

#include "policies/grasp_synergy.h"
#include "policies/hand_policy.h"
#include "policies/param_fields.h"

#include <array>
#include <memory>
#include <string_view>
#include <vector>

namespace griplab::policies {

struct TactileSynergyParams {
  static constexpr std::string_view kKeyPrefix = "policy.";

  double period_s = 0.01;  ///< control period (100 Hz) [s]
  /// G: normal force per unit tangential force. 3 covers the smallest friction coefficient of
  /// the experiments' draws (0.4, needing 2.5) with a margin; a per-finger ratio, since f_n and
  /// f_t are both means over the same fingers.
  double G = 3.0;
  double normal_offset_N = 0.3;  ///< f_n^offset: the force of the initial grasp [N]
  double band_width_N = 0.3;     ///< w_thr: f_n^high - f_n^low [N]
  /// K: grasp-size change per newton of force error per period [m/N]. On the LEAP Hand's
  /// servos (3 N m/rad) the tripod synergy makes about 0.1 N of mean normal force per mm of
  /// size below the contact size (traces of syn_pick_place), so K = 1 mm/N is a loop gain of
  /// 0.1 per period: a 0.1 s time constant, short beside the lift's load transfer (at 0.25 mm/N,
  /// 0.4 s, the grip lagged the load and heavy objects slid out at the lift's start).
  double K_m_per_N = 1e-3;
  double close_speed_m_s = 0.03;     ///< how fast g falls before the first contact [m/s]
  double contact_threshold_N = 0.05;  ///< a sensor is in touch at this normal force [N]
  double release_margin_deg = 10.0;   ///< past 90 deg from gravity before RELEASE [deg]
  /// Least net force F whose direction counts (arming and RELEASE) [N]; below the
  /// lightest object's weight (0.2 N) and above the sensors' noise (0.01 N per axis).
  double release_min_N = 0.1;
  /// How long, at every update, the load must point along gravity to arm and against it to
  /// RELEASE [s]; 3 updates at the default period (header).
  double confirm_s = 0.03;

  static constexpr auto fields() {
    using P = TactileSynergyParams;
    return std::array{
        ParamField<P>{"period_s", &P::period_s, "s", "control period", ValidRange::positive()},
        ParamField<P>{"G", &P::G, "1", "desired normal force per unit tangential force", ValidRange::non_negative()},
        ParamField<P>{"normal_offset_N", &P::normal_offset_N, "N", "f_n^offset: the initial grasp's normal force",
                      ValidRange::positive()},
        ParamField<P>{"band_width_N", &P::band_width_N, "N", "w_thr: width of the normal-force band",
                      ValidRange::non_negative()},
        ParamField<P>{"K_m_per_N", &P::K_m_per_N, "m/N", "grasp-size change per newton of error per period",
                      ValidRange{0.0, false, 0.01, true}},
        ParamField<P>{"close_speed_m_s", &P::close_speed_m_s, "m/s", "grasp-size speed before the first contact",
                      ValidRange{0.0, false, 1.0, true}},
        ParamField<P>{"contact_threshold_N", &P::contact_threshold_N, "N", "normal force at which a sensor is in touch",
                      ValidRange::positive()},
        ParamField<P>{"release_margin_deg", &P::release_margin_deg, "deg",
                      "angle past 90 deg from gravity before RELEASE", ValidRange{0.0, true, 90.0, false}},
        ParamField<P>{"release_min_N", &P::release_min_N, "N", "least net fingertip force whose direction counts",
                      ValidRange::positive()},
        ParamField<P>{"confirm_s", &P::confirm_s, "s", "how long the load must point along (arm) or against (release) gravity",
                      ValidRange{0.0, true, 10.0, true}},
    };
  }

  [[nodiscard]] std::vector<std::string> validate() const { return check_fields(*this); }
};

/// The grasp-size change of the band law for one period (header): negative closes.
[[nodiscard]] double band_size_step_m(double normal_N, double normal_low_N, double normal_high_N, double K_m_per_N);

/// The angle between `f_W` and gravity (world -z) [rad], in [0, pi]; 0 for a zero force.
[[nodiscard]] double angle_from_gravity_rad(const Eigen::Vector3d& f_W);

class TactileSynergy final : public HandPolicy {
 public:
  using Params = TactileSynergyParams;
  static constexpr std::string_view kName = "tactile_synergy";
  static constexpr std::string_view kDescription =
      "tactile synergy: one grasp size kept in a normal-force band set by the tangential force, released "
      "when the tangential force turns against gravity (Dimou et al. 2022)";

  /// Throws std::invalid_argument for bad parameters or a context without a synergy, or one
  /// whose postures or sensors do not fit the hand.
  TactileSynergy(const Params& params, const HandPolicyContext& context);

  void start(const Eigen::VectorXd& q, const Eigen::VectorXd& q_command) override;
  const Eigen::VectorXd& update(const HandObservation& observation) override;
  [[nodiscard]] double period_s() const override { return params_.period_s; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& target_forces_W() const override { return target_W_; }
  [[nodiscard]] GraspEstimate estimate() const override { return estimate_; }
  [[nodiscard]] bool closes_hand() const override { return true; }
  [[nodiscard]] HandPolicyStage stage() const override;
  void reset() override;
  [[nodiscard]] std::string_view name() const override { return kName; }

  [[nodiscard]] double grasp_size_m() const { return size_m_; }
  /// True once the net force F has carried the object's weight (header).
  [[nodiscard]] bool armed() const { return armed_; }

 private:
  enum class State { close, grasp, release };
  /// Reads f_n, F, f_t and who touches from the type's sensors.
  void read(const Observation& sensors);
  void step_state();

  Params params_;
  std::shared_ptr<const GraspSynergy> synergy_;
  int sensors_;
  State state_ = State::close;
  bool established_ = false;
  bool armed_ = false;
  bool carrying_ = false;
  double load_s_ = 0.0;     ///< how long F has carried a load
  double against_s_ = 0.0;  ///< how long it has pointed against gravity past the margin
  double size_m_ = 0.0;
  // The last reading.
  double normal_N_ = 0.0;
  double tangential_N_ = 0.0;
  Eigen::Vector3d net_force_W_ = Eigen::Vector3d::Zero();  ///< F
  int touching_ = 0;
  bool thumb_touching_ = false;
  GraspEstimate estimate_;
  std::vector<Eigen::Vector3d> target_W_;
  Eigen::VectorXd q_command_;
};

}  // namespace griplab::policies
