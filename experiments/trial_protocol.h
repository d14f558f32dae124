#pragma once
// The sequence of one pinch trial (SPEC §5; issue "simulation core"), all times in s of
// simulated time:
//
//   settle   hand open around the object, the object settles on the table   (settle_s)
//   close    fingers close at the hand's closing speed, force-limited to the initial grip,
//            until both pads touch (at most close_timeout_s)
//   squeeze  the fingers push with the initial grip while the object still rests (squeeze_s)
//   lift     the wrist rises `lift_height_m` on a smooth cosine profile           (lift_s)
//   hold     the wrist stays still                                              (hold_s)
//
// The grip policy runs from `squeeze` on. Peak lift acceleration is
// (pi^2 / 2) lift_height_m / lift_s^2 (0.062 m/s^2 with the defaults, 0.6 % of g), so a
// grip that is 2 % above the Coulomb minimum also holds during the lift.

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
  double trace_rate_Hz = 200.0;       ///< sample rate of `griplab trace` time series

  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace griplab::experiments
