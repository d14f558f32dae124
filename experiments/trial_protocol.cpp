#include "experiments/trial_protocol.h"

#include "engine/field_check.h"
#include "experiments/number_format.h"

#include <cmath>
#include <string>

namespace griplab::experiments {

std::vector<std::string> TrialProtocol::validate(double time_step_s) const {
  engine::FieldCheck c("protocol");
  c.non_negative("settle_s", settle_s);
  c.positive("close_timeout_s", close_timeout_s);
  c.positive("contact_threshold_N", contact_threshold_N);
  c.non_negative("squeeze_s", squeeze_s);
  c.non_negative("lift_height_m", lift_height_m);
  c.positive("lift_s", lift_s);
  c.non_negative("hold_s", hold_s);
  c.require(squeeze_rate_per_s > 0.0 && squeeze_rate_per_s <= 100.0, "squeeze_rate_per_s",
            squeeze_rate_per_s, "must be in (0, 100]");
  c.require(squeeze_extra >= 0.0 && squeeze_extra <= 2.0, "squeeze_extra", squeeze_extra,
            "must be in [0, 2]");
  c.non_negative("pour_mass_kg", pour_mass_kg);
  c.non_negative("pour_start_s", pour_start_s);
  c.positive("pour_s", pour_s);
  c.require(pour_rate_variation >= 0.0 && pour_rate_variation < 1.0, "pour_rate_variation",
            pour_rate_variation, "must be in [0, 1)");
  c.require(pour_segments >= 1 && pour_segments <= 1000, "pour_segments", pour_segments,
            "must be in [1, 1000]");
  c.require(trace_rate_Hz > 0.0 && trace_rate_Hz <= 1e6, "trace_rate_Hz", trace_rate_Hz,
            "must be in (0, 1e6]");
  c.require(place_s >= 0.0 && place_s <= 600.0, "place_s", place_s, "must be in [0, 600]");
  c.require(place_speed_m_s > 0.0 && place_speed_m_s <= 1.0, "place_speed_m_s", place_speed_m_s, "must be in (0, 1]");
  c.require(release_s >= 0.0 && release_s <= 600.0, "release_s", release_s, "must be in [0, 600]");
  c.require(max_sim_s > 0.0 && max_sim_s <= 1e6, "max_sim_s", max_sim_s, "must be in (0, 1e6]");
  c.require(max_steps >= 1.0 && max_steps <= 1e12, "max_steps", max_steps, "must be in [1, 1e12]");
  std::vector<std::string> problems = std::move(c).problems();
  for (std::string& p : validate_arm_waypoints(arm_waypoints)) problems.push_back(std::move(p));
  for (std::string& p : push.validate(transport_s() + hold_s)) problems.push_back(std::move(p));
  for (std::string& p : receiver.validate(transport_s() + hold_s)) problems.push_back(std::move(p));
  const double longest = longest_trial_s();
  if (std::isfinite(longest) && longest > max_sim_s) {
    problems.push_back("protocol: settle_s + close_timeout_s + squeeze_s + lift_s + transport + hold_s"
                       " (+ place_s + release_s) = " +
                       format_number(longest) + " s: more than protocol.max_sim_s = " +
                       format_number(max_sim_s) + " s (raise it to run longer trials)");
  } else if (std::isfinite(longest) && time_step_s > 0.0 && longest / time_step_s > max_steps) {
    problems.push_back("protocol: " + format_number(longest) + " s at world.time_step_s = " +
                       format_number(time_step_s) + " s is " +
                       format_number(std::ceil(longest / time_step_s)) +
                       " steps: more than protocol.max_steps = " + format_number(max_steps) +
                       " (raise it to run longer trials)");
  }
  return problems;
}

const char* phase_name(LiftPhase phase) {
  switch (phase) {
    case LiftPhase::settle: return "settle";
    case LiftPhase::close: return "close";
    case LiftPhase::squeeze: return "squeeze";
    case LiftPhase::lift: return "lift";
    case LiftPhase::transport: return "transport";
    case LiftPhase::hold: return "hold";
    case LiftPhase::place: return "place";
    case LiftPhase::release: return "release";
    case LiftPhase::done: return "done";
  }
  return "";
}

LiftPhase next_timed_phase(LiftPhase phase, double in_phase_s, const TrialProtocol& p) {
  switch (phase) {
    case LiftPhase::settle: return in_phase_s >= p.settle_s ? LiftPhase::close : phase;
    case LiftPhase::squeeze: return in_phase_s >= p.squeeze_s ? LiftPhase::lift : phase;
    case LiftPhase::lift:
      if (in_phase_s < p.lift_s) return phase;
      return p.transport_s() > 0.0 ? LiftPhase::transport : LiftPhase::hold;
    case LiftPhase::transport: return in_phase_s >= p.transport_s() ? LiftPhase::hold : phase;
    case LiftPhase::hold:
      if (in_phase_s < p.hold_s) return phase;
      return p.places() ? LiftPhase::place : LiftPhase::done;
    case LiftPhase::place: return in_phase_s >= p.place_s ? LiftPhase::release : phase;
    case LiftPhase::release: return in_phase_s >= p.release_s ? LiftPhase::done : phase;
    case LiftPhase::close:
    case LiftPhase::done: return phase;
  }
  return phase;
}

double place_depth_m(double t_s, double speed_m_s) {
  const double T = kPlaceRamp_s;
  if (t_s <= 0.0) return 0.0;
  if (t_s < T) return 0.5 * speed_m_s * (t_s - T / std::numbers::pi * std::sin(std::numbers::pi * t_s / T));
  return speed_m_s * (t_s - 0.5 * T);
}

double lift_offset_m(LiftPhase phase, double in_phase_s, const TrialProtocol& p) {
  if (phase == LiftPhase::lift) return p.lift_height_m * cosine_blend(in_phase_s / p.lift_s);
  if (phase == LiftPhase::transport || phase == LiftPhase::hold) return p.lift_height_m;
  return 0.0;
}

Eigen::Isometry3d hand_target_W(LiftPhase phase, double in_phase_s, const TrialProtocol& p,
                                const ArmTrajectory& arm, const Eigen::Isometry3d& T_W_H_start) {
  Eigen::Isometry3d T_W_H = T_W_H_start;
  T_W_H.translation().z() += lift_offset_m(phase, in_phase_s, p);
  if (phase == LiftPhase::transport) return arm.pose_W(in_phase_s, T_W_H);
  if (phase == LiftPhase::hold) return arm.pose_W(arm.duration_s(), T_W_H);
  return T_W_H;
}

}  // namespace griplab::experiments
