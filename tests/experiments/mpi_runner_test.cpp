// The MPI run itself is tested end to end by tests/experiments/mpi_compare.sh (under mpirun);
// here: when griplab decides that it was started by an MPI launcher.

#include "experiments/mpi_runner.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string>

namespace griplab::experiments {
namespace {

using Environment = std::map<std::string, std::string>;

/// launcher_world_size with `env` as the whole environment.
std::uint64_t world_size(const Environment& env) {
  return launcher_world_size([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

TEST(LauncherWorldSize, NoLauncherIsZero) {
  EXPECT_EQ(world_size(Environment{}), 0u);
  EXPECT_EQ(world_size(Environment{{"SLURM_NTASKS", "8"}}), 0u);  // a batch job, no launcher
}

TEST(LauncherWorldSize, ReadsOpenMpiAndPmi) {
  EXPECT_EQ(world_size(Environment{{"OMPI_COMM_WORLD_SIZE", "4"}}), 4u);
  EXPECT_EQ(world_size(Environment{{"PMI_SIZE", "16"}}), 16u);
  EXPECT_EQ(world_size(Environment{{"OMPI_COMM_WORLD_SIZE", "1"}}), 1u);
}

TEST(LauncherWorldSize, IgnoresUnparsableValues) {
  EXPECT_EQ(world_size(Environment{{"OMPI_COMM_WORLD_SIZE", ""}}), 0u);
  EXPECT_EQ(world_size(Environment{{"OMPI_COMM_WORLD_SIZE", "4x"}}), 0u);
  EXPECT_EQ(world_size(Environment{{"OMPI_COMM_WORLD_SIZE", "-2"}, {"PMI_SIZE", "3"}}), 3u);
}

TEST(MpiSession, InactiveWithoutLauncher) {
  if (launcher_world_size(std::getenv) > 1) GTEST_SKIP() << "running under an MPI launcher";
  int argc = 1;
  char name[] = "griplab";
  char* args[] = {name, nullptr};
  char** argv = args;
  const MpiSession session(argc, argv);
  EXPECT_FALSE(session.active());
  EXPECT_FALSE(session.is_worker());
  EXPECT_EQ(session.size(), 1);
  EXPECT_EQ(session.rank(), 0);
}

}  // namespace
}  // namespace griplab::experiments
