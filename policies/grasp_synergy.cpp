#include "policies/grasp_synergy.h"

#include <algorithm>
#include <stdexcept>

namespace griplab::policies {

GraspSynergy::GraspSynergy(std::string type, std::vector<SynergySample> samples, std::vector<int> sensors)
    : type_(std::move(type)), samples_(std::move(samples)), sensors_(std::move(sensors)) {
  const std::string what = "grasp synergy \"" + type_ + "\": ";
  if (samples_.size() < 2) throw std::invalid_argument(what + "needs at least two postures");
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (samples_[i].q.size() != samples_.front().q.size() || samples_[i].q.size() == 0) {
      throw std::invalid_argument(what + "every posture needs the same, non-zero number of joints");
    }
    if (i > 0 && !(samples_[i].size_m > samples_[i - 1].size_m)) {
      throw std::invalid_argument(what + "grasp sizes must increase strictly");
    }
  }
  if (sensors_.empty()) throw std::invalid_argument(what + "needs at least one tactile sensor");
  for (const int s : sensors_) {
    if (s < 0) throw std::invalid_argument(what + "sensor indices must be >= 0");
  }
}

Eigen::VectorXd GraspSynergy::posture(double size_m) const {
  if (!(size_m > min_size_m())) return samples_.front().q;
  if (!(size_m < max_size_m())) return samples_.back().q;
  const auto above = std::upper_bound(samples_.begin(), samples_.end(), size_m,
                                      [](double g, const SynergySample& s) { return g < s.size_m; });
  const SynergySample& hi = *above;
  const SynergySample& lo = *(above - 1);
  const double u = (size_m - lo.size_m) / (hi.size_m - lo.size_m);
  return (1.0 - u) * lo.q + u * hi.q;
}

}  // namespace griplab::policies
