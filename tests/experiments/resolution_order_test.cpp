// How an experiment's values are resolved (experiments/experiment.h): object card < file
// values and --set < grid point < random draw; grids of lists and ranges in key order, the
// last axis fastest; draws within their supports.

#include "experiments/experiment.h"

#include "engine/input_error.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <fstream>

namespace griplab::experiments {
namespace {

using test::write_experiment_file;

constexpr const char* kBase = R"([experiment]
trials_per_group = 4
seed = 3
[object]
card = "egg"
mu = 0.7
[policy]
name = "open_loop"
[sweep]
"object.mass_kg" = { start = 0.1, stop = 0.3, step = 0.1 }
"policy.grip_N" = [1.0, 2.0]
)";

TEST(Resolution, CardThenFileThenGrid) {
  const test::TempDir dir;
  const Experiment e(load_experiment(write_experiment_file(dir, kBase), {}));
  ASSERT_EQ(e.file().group_count(), 6u);  // 3 masses x 2 grips
  ASSERT_EQ(e.trial_count(), 24u);
  // Group g = trial / 4; the last axis (policy.grip_N) varies fastest.
  const double masses[] = {0.1, 0.1, 0.2, 0.2, 0.3, 0.3};
  for (std::uint64_t g = 0; g < 6; ++g) {
    const ResolvedTrial r = e.resolve(4 * g + 1);
    EXPECT_EQ(r.group, g);
    EXPECT_NEAR(r.inputs.scene.object.mass_kg, masses[g], 1e-12) << g;  // grid over the card
    EXPECT_DOUBLE_EQ(r.inputs.scene.object.mu, 0.7);  // the file over the card's 0.5
    EXPECT_EQ(r.object_name, "egg");
  }
}

TEST(Resolution, SetFixesASweptKeyAndOverridesTheFile) {
  const test::TempDir dir;
  const Experiment e(load_experiment(write_experiment_file(dir, kBase), {"object.mass_kg=0.25", "object.mu=0.9"}));
  EXPECT_EQ(e.file().group_count(), 2u);
  EXPECT_DOUBLE_EQ(e.resolve(0).inputs.scene.object.mass_kg, 0.25);
  EXPECT_DOUBLE_EQ(e.resolve(0).inputs.scene.object.mu, 0.9);
}

TEST(Resolution, RandomDrawWinsOverTheGridAndStaysInItsSupport) {
  const test::TempDir dir;
  const std::string text = std::string(kBase) + R"([random]
"object.mass_kg" = { relative = 0.05 }
"object.mu" = { uniform = [0.4, 0.6] }
)";
  const Experiment e(load_experiment(write_experiment_file(dir, text), {}));
  for (std::uint64_t t = 0; t < e.trial_count(); ++t) {
    const ResolvedTrial r = e.resolve(t);
    const double grid_mass = 0.1 * (1 + static_cast<double>(r.group / 2));
    SCOPED_TRACE(testing::Message() << "trial " << t);
    // relative = 0.05: within 5 % of the grid point's value.
    EXPECT_LE(std::abs(r.inputs.scene.object.mass_kg / grid_mass - 1.0), 0.05 + 1e-12);
    EXPECT_GE(r.inputs.scene.object.mu, 0.4);
    EXPECT_LT(r.inputs.scene.object.mu, 0.6);
  }
  // The same trial resolves to the same draw; another trial to another.
  EXPECT_EQ(e.resolve(5).inputs.scene.object.mu, e.resolve(5).inputs.scene.object.mu);
  EXPECT_NE(e.resolve(5).inputs.scene.object.mu, e.resolve(6).inputs.scene.object.mu);
}

TEST(Resolution, ARelativeDrawStaysWithinItsBounds) {
  const test::TempDir dir;
  const std::string text = std::string(kBase) + R"([random]
"object.mass_kg" = { relative = 0.5, min = 0.08, max = 0.12 }
)";
  const Experiment e(load_experiment(write_experiment_file(dir, text), {}));
  bool high = false;
  for (std::uint64_t t = 0; t < e.trial_count(); ++t) {
    const double m = e.resolve(t).inputs.scene.object.mass_kg;
    EXPECT_GE(m, 0.08);
    EXPECT_LE(m, 0.12);
    high = high || m == 0.12;
  }
  EXPECT_TRUE(high) << "+-50 % around grid points of 0.1-0.3 kg reaches the upper bound";
}

// The egg card is a mesh: a shape from --set or the file wins over the card's mesh, a mesh from
// --set over the file's shape.
TEST(Resolution, AShapeOrMeshFromAStrongerSourceDecidesTheShape) {
  const test::TempDir dir;
  const auto file = write_experiment_file(dir, kBase);
  EXPECT_EQ(Experiment(load_experiment(file, {})).resolve(0).inputs.scene.object.shape, engine::ShapeKind::mesh);
  const Experiment boxed(load_experiment(file, {"object.shape=box", "object.size_m=[0.05, 0.05, 0.05]"}));
  EXPECT_EQ(boxed.resolve(0).inputs.scene.object.shape, engine::ShapeKind::box);
  std::string box_text = kBase;
  box_text.replace(box_text.find("mu = 0.7"), 8, "mu = 0.7\nshape = \"box\"\nsize_m = [0.05, 0.05, 0.05]");
  const auto boxed_file = write_experiment_file(dir, box_text);
  EXPECT_EQ(Experiment(load_experiment(boxed_file, {})).resolve(0).inputs.scene.object.shape, engine::ShapeKind::box);
  const std::string egg = std::string(GRIPLAB_SOURCE_DIR) + "/assets/meshes/egg.obj";
  const Experiment meshed(load_experiment(boxed_file, {"object.mesh=" + egg}));
  EXPECT_EQ(meshed.resolve(0).inputs.scene.object.shape, engine::ShapeKind::mesh);
}

}  // namespace
}  // namespace griplab::experiments

namespace griplab::experiments {
namespace {

constexpr const char* kLinkedAndPaired = R"([experiment]
trials_per_group = 3
seed = 11
paired_axes = ["policy.name"]
[object]
card = "egg"
[sweep]
"object.mu" = [0.5, 0.9]
"policy.name" = [{ value = "open_loop", "grip.initial_N" = 2.5 }, { value = "proportional" }]
[random]
"object.mass_kg" = { uniform = [0.05, 0.15] }
)";

TEST(Resolution, ALinkedAxisValueSetsItsOtherKeysWithIt) {
  const test::TempDir dir;
  const Experiment e(load_experiment(write_experiment_file(dir, kLinkedAndPaired), {}));
  ASSERT_EQ(e.file().group_count(), 4u);
  EXPECT_EQ(e.resolve(0).policy_name, "open_loop");
  EXPECT_NEAR(e.resolve(0).policy_params.at("grip_N"), 2.5, 1e-12) << "grip.initial_N came with open_loop";
  EXPECT_EQ(e.resolve(3).policy_name, "proportional");
  EXPECT_EQ(e.resolve(3).policy_params.count("grip_N"), 0u);
}

TEST(Resolution, PairedAxesShareSeedsAndDrawsAndTheOthersDoNot) {
  const test::TempDir dir;
  const Experiment e(load_experiment(write_experiment_file(dir, kLinkedAndPaired), {}));
  for (std::uint64_t k = 0; k < 3; ++k) {
    // Groups 0 and 1 differ by policy only; groups 0 and 2 by mu.
    const ResolvedTrial a = e.resolve(k), b = e.resolve(3 + k), c = e.resolve(6 + k);
    EXPECT_EQ(a.inputs.seed, b.inputs.seed);
    EXPECT_EQ(a.inputs.scene.object.mass_kg, b.inputs.scene.object.mass_kg);
    EXPECT_NE(a.inputs.seed, c.inputs.seed);
  }
  EXPECT_NE(e.resolve(0).inputs.seed, e.resolve(1).inputs.seed) << "trials within a group keep their own seeds";
}

TEST(Resolution, PairedAxesMustBeSwept) {
  const test::TempDir dir;
  std::string text = kLinkedAndPaired;
  text.replace(text.find("[\"policy.name\"]"), 15, "[\"object.mass_kg\"]");
  EXPECT_THROW((void)load_experiment(write_experiment_file(dir, text), {}), griplab::InputError);
}

}  // namespace
}  // namespace griplab::experiments
