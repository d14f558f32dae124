// Pictures of a trial (experiments/snapshot.h): one PNG per requested time, readable, of the
// camera's size, showing the object (its colour) under the hand; the trial's row is the run's;
// the pinch gripper and bad times are refused.

#include "engine/input_error.h"
#include "experiments/experiment_file.h"
#include "experiments/png_image.h"
#include "experiments/snapshot.h"
#include "tests/experiments/test_files.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace griplab::experiments {
namespace {

const std::filesystem::path kExperiments = std::filesystem::path(GRIPLAB_SOURCE_DIR) / "experiments";

int orange_pixels(const RgbImage& image) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int r = image.rgb[i], g = image.rgb[i + 1], b = image.rgb[i + 2];
    n += (r > 2 * b && r > g + 30) ? 1 : 0;
  }
  return n;
}

TEST(Snapshot, WritesOnePictureOfTheSceneAtEachTime) {
  const Experiment e(load_experiment(kExperiments / "leap_static_hold.toml", {}));
  test::TempDir dir;
  const SnapshotResult r = write_snapshots(e, 0, {0.5, 4.0}, dir.path());
  EXPECT_EQ(r.row.outcome, e.run(0).outcome);
  EXPECT_EQ(r.row.metrics.peak_grip_N, e.run(0).metrics.peak_grip_N) << "the same trial as in a run";
  ASSERT_EQ(r.images.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(r.taken_at_s[i], i == 0 ? 0.5 : 4.0);
    EXPECT_LT(r.taken_at_s[i], (i == 0 ? 0.5 : 4.0) + 0.006) << "within one 200 Hz trace sample";
    const RgbImage image = read_png(r.images[i]);
    EXPECT_EQ(image.width, 800);
    EXPECT_EQ(image.height, 600);
    EXPECT_GT(orange_pixels(image), 500) << r.images[i];
  }
}

TEST(Snapshot, RefusesThePinchGripperAndBadTimes) {
  const Experiment pinch(load_experiment(kExperiments / "smoke.toml", {}));
  test::TempDir dir;
  EXPECT_THROW((void)write_snapshots(pinch, 0, {1.0}, dir.path()), InputError);
  const Experiment hand(load_experiment(kExperiments / "leap_static_hold.toml", {}));
  for (const std::vector<double>& bad : {std::vector<double>{}, {2.0, 1.0}, {-1.0}, {std::nan("")}}) {
    EXPECT_THROW((void)write_snapshots(hand, 0, bad, dir.path()), InputError);
  }
  EXPECT_THROW((void)read_png(dir.path() / "missing.png"), InputError);
}

}  // namespace
}  // namespace griplab::experiments
