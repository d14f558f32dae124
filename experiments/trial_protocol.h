#pragma once
// The sequence of one pinch trial (SPEC §5; issue "simulation core"), all times in s of
// simulated time:
//
//   settle   hand open around the object, the object settles on the table   (settle_s)
//   close    fingers close at the hand's closing speed, force-limited to the initial grip,
//            until both pads touch (at most close_timeout_s)
//   squeeze  the fingers push with the initial grip while the object still rests (squeeze_s)
//   lift     the wrist rises `lift_height_m` on a smooth cosine profile           (lift_s)
//   transport the arm follows `arm_waypoints` from the lifted pose (arm_trajectory.h);
//            only when there are waypoints                       (the last waypoint's t_s)
//   hold     the wrist stays still                                              (hold_s)
//   place    articulated hands, when place_s > 0: the arm lowers the hand at place_speed_m_s
//            (reached on a cosine ramp over kPlaceRamp_s) until the hand policy reports
//            RELEASE, then stops where it is; at most place_s
//   release  the arm stays where the place phase left it while the hand lets go  (release_s)
//
// The grip policy runs from `close` on. Slip is judged after the lift (during the hold):
// sliding while the load builds up during the lift is part of the lift. Peak lift acceleration is
// (pi^2 / 2) lift_height_m / lift_s^2 (0.062 m/s^2 with the defaults, 0.6 % of g), so a
// grip that is 2 % above the Coulomb minimum also holds during the lift.

#include "experiments/arm_trajectory.h"
#include "experiments/object_push.h"
#include "experiments/object_receiver.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace griplab::experiments {

struct TrialProtocol {
  double settle_s = 0.2;
  double close_timeout_s = 3.0;
  double contact_threshold_N = 0.05;  ///< ideal pad normal force that counts as touching
  double squeeze_s = 0.3;
  double lift_height_m = 0.05;
  double lift_s = 2.0;
  double hold_s = 5.0;
  /// Mass poured into the object during the hold (LGC Fig. 5: 75 mL of water in ~1 s);
  /// 0 = none. The pour starts `pour_start_s` into the hold and lasts `pour_s`; its rate
  /// varies randomly per trial: `pour_segments` equal time slices whose rates are
  /// 1 + pour_rate_variation * U(-1, 1), normalized to the total mass.
  double pour_mass_kg = 0.0;
  double pour_start_s = 1.0;
  double pour_s = 1.0;
  double pour_rate_variation = 0.3;
  int pour_segments = 8;
  /// Articulated hands (hand_trial.h): the squeeze along the card's delta_q_grasp advances
  /// each finger's step s by this rate until its fingertip sensor reads contact [1/s]; then
  /// the pre-computed squeeze (the baseline of TacDexGrasp [10]) adds `squeeze_extra` to every
  /// touching finger's s over `squeeze_s`, a depth fixed before any benchmark runs.
  double squeeze_rate_per_s = 0.5;
  double squeeze_extra = 0.05;
  /// The transport after the lift: 7 numbers per waypoint (arm_trajectory.h); empty = none.
  std::vector<double> arm_waypoints;
  /// Articulated hands: a push on the object after the lift (object_push.h); none by default.
  ObjectPush push;
  /// Articulated hands: a receiver pulling the object after the lift (object_receiver.h).
  ObjectReceiver receiver;
  /// Articulated hands: the place phase after the hold (header); 0 = none.
  double place_s = 0.0;
  double place_speed_m_s = 0.05;
  double release_s = 1.0;
  double trace_rate_Hz = 200.0;       ///< sample rate of `griplab trace` time series
  /// Bound on one trial's simulated time, settle + close_timeout + squeeze + lift + hold [s]:
  /// a longer protocol is refused, so that no file can make a trial run for days.
  double max_sim_s = 600.0;
  /// Bound on one trial's steps, that simulated time over world.time_step_s.
  double max_steps = 1e7;

  /// Duration of the transport phase: the last waypoint's time, 0 without waypoints [s].
  [[nodiscard]] double transport_s() const {
    return arm_waypoints.size() >= kArmWaypointFields ? arm_waypoints[arm_waypoints.size() - kArmWaypointFields] : 0.0;
  }
  /// The longest a trial can run, in simulated time [s].
  [[nodiscard]] double longest_trial_s() const {
    const double place = place_s > 0.0 ? place_s + release_s : 0.0;
    return settle_s + close_timeout_s + squeeze_s + lift_s + transport_s() + hold_s + place;
  }
  [[nodiscard]] bool places() const { return place_s > 0.0; }
  /// Every bad field; `time_step_s` is the world's step, for the step bound.
  [[nodiscard]] std::vector<std::string> validate(double time_step_s) const;
};

/// The phases of a lift trial, in order (the header comment).
enum class LiftPhase { settle, close, squeeze, lift, transport, hold, place, release, done };

/// After the lift: the hand is carried (transport) or held.
[[nodiscard]] inline bool is_lifted(LiftPhase phase) {
  return phase == LiftPhase::lift || phase == LiftPhase::transport || phase == LiftPhase::hold;
}

/// From the lift on: the arm carries what the hand holds (lift, transport, hold, place,
/// release), the phases in which a hand policy's HandObservation::carrying is set.
[[nodiscard]] inline bool is_carried(LiftPhase phase) {
  return is_lifted(phase) || phase == LiftPhase::place || phase == LiftPhase::release;
}

[[nodiscard]] const char* phase_name(LiftPhase phase);

/// The phase after `phase` once `in_phase_s` of it have passed, for the timed phases (settle,
/// squeeze, lift, hold); `close` and `done` are returned unchanged: when the fingers have
/// closed is the protocol's to decide.
[[nodiscard]] LiftPhase next_timed_phase(LiftPhase phase, double in_phase_s,
                                         const TrialProtocol& protocol);

/// Height of the hand above its start, `in_phase_s` into `phase` [m]: a cosine profile of
/// lift_height_m over lift_s, then held.
[[nodiscard]] double lift_offset_m(LiftPhase phase, double in_phase_s, const TrialProtocol& protocol);

/// The arm's target for the hand frame, `in_phase_s` into `phase`, from the hand's pose at the
/// start of the trial: still until the lift, raised by lift_offset_m, carried along `arm`
/// (built from protocol.arm_waypoints) in transport, at the path's end in the hold.
[[nodiscard]] Eigen::Isometry3d hand_target_W(LiftPhase phase, double in_phase_s,
                                              const TrialProtocol& protocol, const ArmTrajectory& arm,
                                              const Eigen::Isometry3d& T_W_H_start);

/// Rise time of the place phase's lowering speed [s].
inline constexpr double kPlaceRamp_s = 0.2;

/// How far the place phase has lowered the hand `in_phase_s` into it [m]: the speed rises as
/// v cosine_blend(t / kPlaceRamp_s), so the depth is v/2 (t - T/pi sin(pi t/T)) over the ramp
/// T and v (t - T/2) after it (peak acceleration pi v / (2 T): 0.39 m/s^2 at 0.05 m/s).
[[nodiscard]] double place_depth_m(double in_phase_s, double speed_m_s);

/// Smooth 0 -> 1 over [0, 1] with zero velocity at both ends (the lift and squeeze profiles).
[[nodiscard]] inline double cosine_blend(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 0.5 * (1.0 - std::cos(std::numbers::pi * s));
}

}  // namespace griplab::experiments
