// Cost of one Azure Kinect NFOV depth frame (640 x 576 rays, engine/camera/depth_frame.h)
// through Embree: a table, the LGC tomato mesh and a sphere filling the middle of the view,
// one coherent ray stream per image row on one thread. Reports ms per frame and rays per second:
//
//   build/tests/depth_camera_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "engine/camera/depth_frame.h"
#include "engine/camera/depth_noise.h"
#include "engine/mesh_import.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace griplab::engine;

struct BenchScene {
  RayScene scene;
  PinholeCamera camera;

  BenchScene() {
    const int table = scene.add_box(Eigen::Vector3d(2.0, 2.0, 0.05));
    scene.set_pose(table, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.025)));
    const TriangleMesh tomato =
        load_mesh(std::filesystem::path(GRIPLAB_SOURCE_DIR) / "assets/meshes/tomato.obj", MeshImportOptions{});
    std::vector<std::array<int, 3>> triangles;
    for (const auto& t : tomato.triangles) {
      triangles.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
    }
    const int fruit = scene.add_triangles(tomato.vertices_m, triangles);
    scene.set_pose(fruit, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.03)));
    const int ball = scene.add_sphere(0.035);
    scene.set_pose(ball, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.05, 0.035)));
    camera.look_at(Eigen::Vector3d(0.0, -0.6, 0.6), Eigen::Vector3d(0.05, 0.0, 0.03));
  }
};

void BM_AzureKinectDepthFrame(benchmark::State& state) {
  BenchScene s;
  for (auto _ : state) {
    DepthFrame f = capture_depth(s.scene, s.camera);
    benchmark::DoNotOptimize(f.depth_m.data());
  }
  state.SetItemsProcessed(state.iterations() * 640 * 576);
}
BENCHMARK(BM_AzureKinectDepthFrame)->Unit(benchmark::kMillisecond);

void BM_DepthNoise(benchmark::State& state) {
  BenchScene s;
  const DepthFrame ideal = capture_depth(s.scene, s.camera);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    DepthFrame f = with_noise(ideal, s.camera, DepthNoise{}, seed++);
    benchmark::DoNotOptimize(f.depth_m.data());
  }
}
BENCHMARK(BM_DepthNoise)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
