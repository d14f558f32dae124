// Cost of one TacDexGrasp update (policies/tacdexgrasp.h: Eq. 5's estimates and windows, the
// QP, Eq. 6 over 16 joints) for the LEAP Hand's four fingertips around an object, readings
// cycling through 64 noisy samples of a hold:
//
//   build/tests/tacdexgrasp_update_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "policies/tacdexgrasp.h"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace griplab::policies;

constexpr int kJoints = 16;
constexpr int kFingers = 4;

std::vector<HandObservation> hold_samples() {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<HandObservation> out;
  for (int n = 0; n < 64; ++n) {
    HandObservation o;
    o.q = Eigen::VectorXd::Constant(kJoints, 0.3);
    for (int f = 0; f < kFingers; ++f) {
      // Sensors around the object's vertical axis, z_T pointing at it, x_T up.
      const double angle = f == 3 ? M_PI : 0.4 * (f - 1);
      const Eigen::Vector3d z_T(-std::cos(angle), -std::sin(angle), 0.0), x_T(0.0, 0.0, 1.0);
      TactileObservation t;
      t.T_W_T.linear() << x_T, z_T.cross(x_T), z_T;
      t.normal_N = (f == 3 ? 1.5 : 0.5) + noise(rng);
      t.shear_T = Eigen::Vector2d(-0.12 + noise(rng), noise(rng));
      o.sensors.tactile.push_back(t);
      std::mt19937_64 jr(static_cast<unsigned>(f));
      std::uniform_real_distribution<double> u(-0.05, 0.05);
      Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, kJoints);
      for (int j = 4 * f; j < 4 * f + 4; ++j) J.col(j) = Eigen::Vector3d(u(jr), u(jr), u(jr));
      o.J_W.push_back(J);
    }
    out.push_back(o);
  }
  return out;
}

void BM_TacDexGraspUpdate(benchmark::State& state) {
  const std::vector<HandObservation> samples = hold_samples();
  TacDexGrasp policy(TacDexGraspParams{}, kJoints, kFingers);
  policy.start(samples[0].q, samples[0].q);
  size_t n = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = policy.update(samples[n++ % samples.size()]);
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_TacDexGraspUpdate);

}  // namespace

BENCHMARK_MAIN();
