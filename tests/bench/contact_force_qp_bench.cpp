// Cost of one solve of the contact force QP (policies/contact_force_qp.h), beside Ipopt (an
// interior-point solver, like the paper's Clarabel) and CGAL's exact solver, all on the same
// 1024 random instances (tests/support/random_qp_instance.h). Medians over repetitions:
//
//   build/tests/contact_force_qp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Cold: every solve from the unconstrained optimum (no warm start), instance after instance.
// ControlLoop: the policy's use, at 1 kHz: f^prev is the previous solve's answer, G turns and
// grows a little per step and the warm start is the previous solve's.

#include "policies/contact_force_qp.h"

#include "tests/support/cgal_contact_qp.h"
#include "tests/support/ipopt_contact_qp.h"
#include "tests/support/random_qp_instance.h"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <vector>

namespace {

using namespace griplab;

std::vector<test_support::RandomQpInstance> instances(int contacts, int facets) {
  std::mt19937_64 rng(77);
  std::vector<test_support::RandomQpInstance> out;
  for (int n = 0; n < 1024; ++n) out.push_back(test_support::random_qp_instance(rng, contacts, facets));
  return out;
}

void BM_GriplabQpCold(benchmark::State& state) {
  const auto pool = instances(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  policies::ContactForceQp qp(pool[0].settings);
  size_t n = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const test_support::RandomQpInstance& q = pool[n++ % pool.size()];
    qp.reset();
    const policies::ContactForceQpSolution& s = qp.solve(q.contacts, q.G_W, q.mu);
    iterations += s.iterations;
    benchmark::DoNotOptimize(s.force[0].x_C);
  }
  state.counters["newton_steps"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GriplabQpCold)->ArgNames({"m", "facets"})->Args({4, 8})->Args({2, 4})->Args({5, 16});

void BM_GriplabQpControlLoop(benchmark::State& state) {
  test_support::RandomQpInstance q = instances(4, 8)[0];
  for (policies::QpContact& c : q.contacts) c.normal_min_N = 0.0;
  policies::ContactForceQp qp(q.settings);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(1e-3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  double iterations = 0.0;
  for (auto _ : state) {
    const policies::ContactForceQpSolution& s = qp.solve(q.contacts, q.G_W, q.mu);
    for (size_t i = 0; i < q.contacts.size(); ++i) q.contacts[i].f_previous_C = s.force[i].x_C;
    q.G_W = turn * q.G_W;
    iterations += s.iterations;
    benchmark::DoNotOptimize(s.force[0].x_C);
  }
  state.counters["newton_steps"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GriplabQpControlLoop);

void BM_IpoptQp(benchmark::State& state) {
  const auto pool = instances(4, 8);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = test_support::quiet_ipopt();
  size_t n = 0;
  for (auto _ : state) {
    Ipopt::SmartPtr<test_support::IpoptContactQp> problem = new test_support::IpoptContactQp(pool[n++ % pool.size()]);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);
    if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) {
      state.SkipWithError("Ipopt did not solve an instance");
      break;
    }
    benchmark::DoNotOptimize(problem->x().data());
  }
}
BENCHMARK(BM_IpoptQp)->Unit(benchmark::kMicrosecond);

void BM_CgalExactQp(benchmark::State& state) {
  const auto pool = instances(4, 8);
  size_t n = 0;
  for (auto _ : state) {
    const auto x = test_support::solve_with_cgal(pool[n++ % pool.size()]);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_CgalExactQp)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
