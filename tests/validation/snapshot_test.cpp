// Pictures of a trial (experiments/snapshot.h): one PNG per requested time, readable, of the
// camera's size, showing the object (its colour) under the hand, for the LEAP Hand and the pinch
// gripper; the trial's row is the run's; bad times are refused. Stage pictures: the camera's view for a
// predicted grasp, then the pre-grasp, lift, hold and end; force bars appear where the
// fingertips press.

#include "engine/input_error.h"
#include "experiments/experiment_file.h"
#include "experiments/png_image.h"
#include "experiments/snapshot.h"
#include "tests/experiments/test_files.h"

#include <gtest/gtest.h>

#include <cmath>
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

int red_pixels(const RgbImage& image) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int r = image.rgb[i], g = image.rgb[i + 1], b = image.rgb[i + 2];
    n += (r > 3 * g && r > 3 * b && r > 60) ? 1 : 0;
  }
  return n;
}

TEST(Snapshot, StagePicturesOfAPredictedGraspBeginWithTheCamerasView) {
  const Experiment e(load_experiment(kExperiments / "grasp_prediction.toml",
                                     {"experiment.trials_per_group=1", "object.card=ycb_apple",
                                      "grasp.source=prediction", "protocol.hold_s=0.2"}));
  test::TempDir dir;
  const SnapshotResult r = write_stage_snapshots(e, 0, dir.path(), {.forces = true});
  ASSERT_EQ(r.images.size(), 5u);
  const char* names[] = {"camera", "pregrasp", "lift", "hold", "end"};
  for (std::size_t i = 0; i < r.images.size(); ++i) {
    EXPECT_EQ(r.images[i].filename(), "trial-0-" + std::string(names[i]) + ".png");
    EXPECT_GT(orange_pixels(read_png(r.images[i])), 200) << r.images[i] << ": the object";
  }
  EXPECT_EQ(read_png(r.images[0]).width, 640) << "the Azure Kinect's frame";
  EXPECT_TRUE(std::isnan(r.taken_at_s[0]));
  EXPECT_EQ(red_pixels(read_png(r.images[1])), 0) << "no fingertip touches at the pre-grasp";
  EXPECT_GT(red_pixels(read_png(r.images[3])), 20) << "the fingertips press while it is held";
}

TEST(Snapshot, DrawsThePinchGripperWithItsPadForces) {
  const Experiment pinch(load_experiment(kExperiments / "smoke.toml", {}));
  test::TempDir dir;
  const SnapshotResult r = write_stage_snapshots(pinch, 1, dir.path(), {.forces = true});
  ASSERT_EQ(r.images.size(), 3u) << "pre-grasp, lift, hold: no camera for the bounding-box grasp, and the "
                                    "pinch trial's last sample is its hold";
  EXPECT_EQ(r.row.outcome, pinch.run(1).outcome);
  EXPECT_GT(orange_pixels(read_png(r.images[0])), 500) << "the muffin";
  EXPECT_EQ(red_pixels(read_png(r.images[0])), 0) << "open pads press nothing";
  EXPECT_GT(red_pixels(read_png(r.images[2])), 20) << "the pads grip while it is held";
}

TEST(Snapshot, RefusesBadTimes) {
  test::TempDir dir;
  const Experiment hand(load_experiment(kExperiments / "leap_static_hold.toml", {}));
  for (const std::vector<double>& bad : {std::vector<double>{}, {2.0, 1.0}, {-1.0}, {std::nan("")}}) {
    EXPECT_THROW((void)write_snapshots(hand, 0, bad, dir.path()), InputError);
  }
  EXPECT_THROW((void)read_png(dir.path() / "missing.png"), InputError);
}

}  // namespace
}  // namespace griplab::experiments
