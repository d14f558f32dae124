#pragma once
// What a policy sees at one policy period (SPEC §1: readings in, commands out, so the same
// policy could drive a real robot). Every value is a measured reading (noise, range and
// resolution applied, sample-and-hold at the sensor's rate); nothing comes from the simulation
// state directly. One type for every hand: a parallel jaw has two tactile sensors (its pads),
// the LEAP Hand four (its fingertips).
//
// Frames:
//   W  world, z up.
//   T  a tactile sensor's frame: origin at the centre of its sensing surface, z_T the
//      surface's outward normal (from the sensor towards the object). For the pinch pads
//      T is the pad frame P of engine/contact_record.h.
//   S  the wrist force/torque sensor's frame.
// Sign convention: forces are those the OBJECT exerts ON THE SENSOR, as in
// engine/contact_record.h; `normal_N` >= 0 is the compressive normal force (-f_T.z).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace griplab::policies {

/// One tactile sensor (pinch pad or fingertip).
struct TactileObservation {
  double normal_N = 0.0;                                    ///< compressive normal force, >= 0
  Eigen::Vector2d shear_T = Eigen::Vector2d::Zero();        ///< (f_T.x, f_T.y) [N]
  Eigen::Isometry3d T_W_T = Eigen::Isometry3d::Identity();  ///< sensor pose at the sample
  /// Unit contact normal from the sensor into the object, frame T: z_T on a flat face, tilted
  /// where a rounded fingertip touches with its side (a shape-sensing pad such as Tac3D
  /// measures it).
  Eigen::Vector3d contact_normal_T = Eigen::Vector3d::UnitZ();

  /// The measured force on the sensor in world frame [N].
  [[nodiscard]] Eigen::Vector3d f_W() const {
    return T_W_T.linear() * Eigen::Vector3d(shear_T.x(), shear_T.y(), -normal_N);
  }
};

/// The wrist 6-axis force/torque sensor, tared at the start of the trial.
struct WristObservation {
  Eigen::Vector3d f_S = Eigen::Vector3d::Zero();    ///< tared force, frame S [N]
  Eigen::Vector3d tau_S = Eigen::Vector3d::Zero();  ///< tared torque about S's origin [N m]
  /// Load force F_L [N]: the tared force along gravity, positive when the hand carries weight
  /// (LGC's one-axis load cell).
  double load_N = 0.0;
};

struct Observation {
  double t_s = 0.0;  ///< simulated time of this update, 0 at the start of the trial [s]
  WristObservation wrist;
  std::vector<TactileObservation> tactile;  ///< in the hand's sensor order

  /// Mean normal force over every tactile sensor [N]: a parallel jaw's grip.
  [[nodiscard]] double mean_normal_N() const {
    if (tactile.empty()) return 0.0;
    double sum = 0.0;
    for (const TactileObservation& s : tactile) sum += s.normal_N;
    return sum / static_cast<double>(tactile.size());
  }
};

}  // namespace griplab::policies
