// Determinism through the real command line (SPEC §2, STYLE habit 8): `griplab run` of the
// same experiment with --jobs 1, 2 and 8 writes byte-identical trials.csv, except wall_s.
// Spawns the built griplab binary on the real smoke experiment (mesh objects, per-trial random
// mass, sensor noise, the load-grip filter) with 4 trials per group, more trials than threads.

#include "tests/experiments/griplab_cli.h"
#include "tests/experiments/test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

using griplab::experiments::test::kGriplab;
using griplab::experiments::test::read_file;
using griplab::experiments::test::run_griplab;
using griplab::experiments::test::TempDir;
using griplab::experiments::test::without_column;

TEST(CsvWithoutColumn, DropsOneColumnAndKeepsQuotedFields) {
  const std::string csv = "a,wall_s,b\n1,0.5,\"x, \"\"y\"\"\nz\"\n2,0.25,\n";
  EXPECT_EQ(without_column(csv, "wall_s"), "a,b\n1,\"x, \"\"y\"\"\nz\"\n2,\n");
  EXPECT_EQ(without_column(csv, "nope"), "");
}

TEST(CliDeterminism, TrialsCsvIsTheSameForOneTwoAndEightJobs) {
  ASSERT_TRUE(fs::is_regular_file(kGriplab)) << kGriplab << " is not built";
  const TempDir dir;
  std::string reference;
  for (const char* jobs : {"1", "2", "8"}) {
    const fs::path out = dir.path() / (std::string("jobs") + jobs);
    ASSERT_EQ(run_griplab({"run", "smoke", "--trials", "4", "--jobs", jobs, "--quiet", "--out",
                           out.string()}),
              0)
        << "--jobs " << jobs;
    const std::string csv = without_column(read_file(out / "trials.csv"), "wall_s");
    ASSERT_FALSE(csv.empty()) << out << "/trials.csv has no wall_s column";
    if (reference.empty()) {
      reference = csv;
      // The header and more trials than the largest thread count: every thread had work.
      EXPECT_GT(std::count(reference.begin(), reference.end(), '\n'), 9);
    } else {
      EXPECT_EQ(csv, reference) << "--jobs " << jobs << " differs from --jobs 1";
    }
  }
}

}  // namespace
