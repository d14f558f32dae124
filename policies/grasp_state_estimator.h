#pragma once
// TacDexGrasp's estimates of friction and load from the fingertips (Eq. 5,
// `../shared/papers/tacdexgrasp.txt`), each followed by its sliding window:
//
//   mu_hat^t = max_i |f_i,t| / f_i,n         over the contacts in touch,
//   G_hat^t  = g / (g + a) sum_i f_i          (a: the hand's upward acceleration),
//   mu^t     = max of the last mu_window mu_hat (a maximum sliding window),
//   G^t      = mean of the last G_window G_hat (an average sliding window).
//
// f_i are the forces the fingers exert ON THE OBJECT, world axes; G is therefore the force the
// contacts must supply (the weight's opposite), as policies/contact_force_qp.h takes it. With
// a = 0 it is the measured load; under an upward acceleration a the fingers carry m (g + a) and
// the factor recovers m g. The windows start full of the initial values, mu_init and G_init
// along +z (Algorithm 1's Init): a window's worth of measurements replaces them. A step
// with no contact in touch repeats the last mu_hat and G_hat (nothing was measured). mu is
// kept within [mu_min, mu_max]: a grasp that carries no tangential load (the object still on
// the table) measures mu_hat = 0, which says nothing about the friction there is; and only
// contacts pressing at least ratio_min_normal_N enter mu_hat, because a light touch's ratio is
// the sensor's noise over a small normal force (a 0.03 N touch with 0.1 N of shear noise reads
// "mu = 3").
//
// Windows are rings allocated once; an update does not allocate.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace griplab::policies {

struct GraspStateEstimatorSettings {
  double mu_init = 0.5;      ///< mu before the first update [-]
  double mu_min = 0.2;       ///< floor of mu [-]
  double mu_max = 1.5;       ///< ceiling of mu [-]
  /// Contacts pressing less than this do not enter mu_hat: the ratio of a light touch is the
  /// sensor's noise over a small number [N].
  double ratio_min_normal_N = 0.1;
  double G_init_N = 0.5;     ///< |G| before the first update, along +z [N]
  int mu_window = 20;        ///< samples in mu's maximum window (>= 1)
  int G_window = 20;         ///< samples in G's average window (>= 1)
  double gravity_m_s2 = 9.81;  ///< g of Eq. 5
};

/// One fingertip contact as measured: in the contact's frame (normal, two tangents).
struct MeasuredContact {
  double normal_N = 0.0;                                     ///< pushing into the object, >= 0
  Eigen::Vector2d tangential_N = Eigen::Vector2d::Zero();    ///< on the object
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();             ///< the whole force on the object
};

class GraspStateEstimator final {
 public:
  static constexpr int kMaxWindow = 100000;

  /// Throws std::invalid_argument naming the setting (windows in [1, kMaxWindow], mu_init >=
  /// mu_min > 0, G_init >= 0, g > 0).
  explicit GraspStateEstimator(const GraspStateEstimatorSettings& settings);

  void reset();
  /// One sample: the contacts in touch and the hand's acceleration along +z [m/s^2].
  void update(std::span<const MeasuredContact> in_touch, double hand_acceleration_up_m_s2);

  [[nodiscard]] double mu() const { return mu_; }
  [[nodiscard]] const Eigen::Vector3d& G_W() const { return G_W_; }

 private:
  GraspStateEstimatorSettings settings_;
  /// The last values.size() samples (the initial value where none was measured yet).
  template <class T>
  struct Ring {
    std::vector<T> values;
    size_t next = 0;
  };
  template <class T>
  static void push(Ring<T>& ring, const T& value) {
    ring.values[ring.next] = value;
    ring.next = (ring.next + 1) % ring.values.size();
  }

  Ring<double> mu_ring_;
  Ring<Eigen::Vector3d> G_ring_;
  double mu_hat_;
  Eigen::Vector3d G_hat_W_;
  double mu_;
  Eigen::Vector3d G_W_;
};

}  // namespace griplab::policies
