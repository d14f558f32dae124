#pragma once
// Moving average of each tactile sensor's ideal normal force over a fixed number of steps
// (object.damage_window_s / time_step_s): the force the peak-grip and damage metrics see, so a
// millisecond impact does not count as a crushing grip. Before the window has filled, the
// missing samples count as 0.

#include <cstddef>
#include <vector>

namespace griplab::experiments {

class ForceWindow final {
 public:
  ForceWindow(int sensors, std::size_t steps)
      : steps_(steps), samples_(static_cast<std::size_t>(sensors) * steps, 0.0),
        sums_(static_cast<std::size_t>(sensors), 0.0) {}

  /// Adds sensor `s`'s force at step `k` and returns the sensor's mean over the window [N].
  double push(int s, long k, double normal_N) {
    double& slot = samples_[static_cast<std::size_t>(s) * steps_ + static_cast<std::size_t>(k) % steps_];
    double& sum = sums_[static_cast<std::size_t>(s)];
    sum += normal_N - slot;
    slot = normal_N;
    return sum / static_cast<double>(steps_);
  }

 private:
  std::size_t steps_;
  std::vector<double> samples_;  ///< ring buffer per sensor
  std::vector<double> sums_;
};

}  // namespace griplab::experiments
