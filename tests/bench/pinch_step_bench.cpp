// Cost per simulated step of a pinch trial, split into Bullet's own stepping and what
// griplab adds around it (sensors, policy, force loop, outcome metrics), and the same cube
// pinch in bare Bullet as the reference for the contact model's cost. Reported as counters:
// us/step in Bullet, us/step in total, and griplab's share of the total.
//
//   build/tests/bench/pinch_step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "experiments/experiment.h"
#include "policies/policy_registry.h"

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace {

using namespace griplab::experiments;

void BM_PinchTrialStep(benchmark::State& state, const char* experiment,
                       std::vector<std::string> sets) {
  sets.push_back("experiment.trials_per_group=1");
  const Experiment e(load_experiment(
      std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments" / (std::string(experiment) + ".toml"),
      sets));
  const ResolvedTrial r = e.resolve(0);
  double bullet_s = 0.0;
  double loop_s = 0.0;
  long steps = 0;
  for (auto _ : state) {
    auto policy = griplab::policies::make_policy(r.policy_name, r.policy_params);
    auto controller = griplab::policies::make_force_controller(r.controller_name, r.controller_params);
    TrialTiming timing;
    benchmark::DoNotOptimize(run_pinch_trial(r.inputs, *policy, *controller, {}, &timing));
    bullet_s += timing.bullet_s;
    loop_s += timing.loop_s;
    steps += timing.steps;
  }
  state.counters["bullet_us_per_step"] = 1e6 * bullet_s / static_cast<double>(steps);
  state.counters["total_us_per_step"] = 1e6 * loop_s / static_cast<double>(steps);
  state.counters["griplab_share_pct"] = 100.0 * (loop_s - bullet_s) / loop_s;
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

// A rigid cube held open loop (critical_mu at 1.10 x the Coulomb grip).
BENCHMARK_CAPTURE(BM_PinchTrialStep, critical_mu_cube, "critical_mu",
                  {"grip.coulomb_factor=1.1", "object.mu=0.5", "object.mass_kg=0.2"})
    ->Unit(benchmark::kMillisecond);
// The muffin mesh with the load-grip filter, shear-compliant pads and sensor noise.
BENCHMARK_CAPTURE(BM_PinchTrialStep, kl_sweep_muffin, "kl_sweep",
                  {"object.card=muffin", "policy.K_L=1.3"})
    ->Unit(benchmark::kMillisecond);


// The same pinch in bare Bullet, as the reference for the contact model's cost: a 50 mm cube
// of 0.2 kg on a table, one box per pad (24 x 24 x 4 mm), each on a slider to a kinematic palm,
// pushed with a constant 1.1 x m g / (2 mu) while the palm lifts 50 mm in 2 s and holds; 30
// iterations, split impulse, two friction directions, Bullet's own box friction. Reported as
// us per 1 kHz step, over the 7.5 s of a critical_mu trial.
class BarePinch {
 public:
  BarePinch() : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    btContactSolverInfo& info = world_.getSolverInfo();
    info.m_numIterations = 30;
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_USE_WARMSTARTING;
    info.m_splitImpulse = 1;
    table_ = add(0.0, &table_shape_, btVector3(0, 0, -0.025));
    cube_ = add(kMass, &cube_shape_, btVector3(0, 0, 0.025));
    cube_->setFriction(kMu);
    palm_ = add(0.0, &palm_shape_, btVector3(0, 0, 0.15));
    palm_->setCollisionFlags(palm_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    for (int side = 0; side < 2; ++side) {
      const double x = side == 0 ? -0.027 : 0.027;
      pads_[side] = add(0.05, &pad_shape_, btVector3(x, 0, 0.025));
      pads_[side]->setFriction(1.0);
      btTransform in_palm = btTransform::getIdentity();
      in_palm.setOrigin(btVector3(x, 0, 0.025 - 0.15));
      sliders_[side] = std::make_unique<btSliderConstraint>(*palm_, *pads_[side], in_palm,
                                                            btTransform::getIdentity(), true);
      sliders_[side]->setLowerLinLimit(-0.05);
      sliders_[side]->setUpperLinLimit(0.05);
      world_.addConstraint(sliders_[side].get(), true);
    }
  }
  ~BarePinch() {
    for (auto& s : sliders_) world_.removeConstraint(s.get());
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
  }

  void step(double t_s) {
    const double lift = t_s < 0.5 ? 0.0 : 0.05 * 0.5 * (1.0 - std::cos(M_PI * std::min(1.0, (t_s - 0.5) / 2.0)));
    btTransform T = btTransform::getIdentity();
    T.setOrigin(btVector3(0, 0, 0.15 + lift));
    palm_->getMotionState()->setWorldTransform(T);
    const double grip = 1.1 * kMass * 9.81 / (2.0 * kMu);
    pads_[0]->applyCentralForce(btVector3(grip, 0, 0));
    pads_[1]->applyCentralForce(btVector3(-grip, 0, 0));
    world_.stepSimulation(1e-3, 0, 1e-3);
  }
  double cube_z() const { return cube_->getWorldTransform().getOrigin().z(); }

 private:
  static constexpr double kMass = 0.2;
  static constexpr double kMu = 0.5;
  btRigidBody* add(double mass, btCollisionShape* shape, const btVector3& p) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0.0) shape->calculateLocalInertia(mass, inertia);
    btTransform T = btTransform::getIdentity();
    T.setOrigin(p);
    states_.push_back(std::make_unique<btDefaultMotionState>(T));
    bodies_.push_back(std::make_unique<btRigidBody>(
        btRigidBody::btRigidBodyConstructionInfo(mass, states_.back().get(), shape, inertia)));
    bodies_.back()->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(bodies_.back().get());
    return bodies_.back().get();
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  btBoxShape table_shape_{btVector3(0.4, 0.4, 0.025)};
  btBoxShape cube_shape_{btVector3(0.025, 0.025, 0.025)};
  btBoxShape palm_shape_{btVector3(0.04, 0.03, 0.01)};
  btBoxShape pad_shape_{btVector3(0.002, 0.012, 0.012)};
  std::vector<std::unique_ptr<btDefaultMotionState>> states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::unique_ptr<btSliderConstraint> sliders_[2];
  btRigidBody* table_ = nullptr;
  btRigidBody* cube_ = nullptr;
  btRigidBody* palm_ = nullptr;
  btRigidBody* pads_[2] = {nullptr, nullptr};
};

void BM_BareBulletPinchStep(benchmark::State& state) {
  constexpr long kSteps = 7500;
  double wall_s = 0.0;
  long steps = 0;
  for (auto _ : state) {
    BarePinch pinch;
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < kSteps; ++k) pinch.step(1e-3 * static_cast<double>(k));
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    steps += kSteps;
    if (pinch.cube_z() < 0.06) state.SkipWithError("the bare pinch dropped the cube");
  }
  state.counters["total_us_per_step"] = 1e6 * wall_s / static_cast<double>(steps);
}
BENCHMARK(BM_BareBulletPinchStep)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
