#pragma once
// The fixed-rate loop every trial protocol runs (pinch_trial.cpp, hand_trial.cpp):
//
//   before_step(k)        phase, sensors, decisions and commands for step k; false: the trial ended
//   scene.step()
//   after_step(k)         ideal state after the step: metrics and failure checks; false: invalid
//   emit_trace()          every `trace_every` steps while tracing, and once more for the state
//                         the trial ended in when that fell between two samples
//
// and the wall times of the loop and of the physics inside it.

#include "engine/scene.h"
#include "experiments/pinch_trial.h"

#include <chrono>

namespace griplab::experiments {

template <class Protocol>
void run_step_loop(Protocol& protocol, engine::Scene& scene, bool tracing, long trace_every,
                   TrialTiming* timing) {
  const auto loop_start = std::chrono::steady_clock::now();
  long steps = 0;
  long last_traced_step = -1;
  for (long k = 0; protocol.before_step(k); ++k) {
    scene.step();
    ++steps;
    if (!protocol.after_step(k)) break;
    if (tracing && k % trace_every == 0) {
      protocol.emit_trace();
      last_traced_step = steps;
    }
  }
  if (tracing && last_traced_step != steps && steps > 0) protocol.emit_trace();
  if (timing) {
    timing->steps = steps;
    timing->bullet_s = scene.physics_wall_s();
    timing->loop_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  }
}

}  // namespace griplab::experiments
