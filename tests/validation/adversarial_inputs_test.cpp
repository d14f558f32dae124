// Bad input, as a new user or an adversary gives it, through the built command line: every
// case must exit with code 2 and a message naming the input, in seconds, within a bounded
// address space (RLIMIT_AS), before any trial runs. And a run stopped by SIGTERM writes its
// reports, exits 143, and resumes to the rows of an uninterrupted run.

#include "../experiments/griplab_cli.h"
#include "../experiments/test_files.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <thread>

namespace griplab::experiments::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr rlim_t kAddressSpace = rlim_t{3} << 30;  // 3 GiB: refusals must not need more
constexpr auto kWallLimit = std::chrono::seconds(20);

struct Outcome {
  int exit_code = -1;  ///< -1: killed (by the wall limit or a signal)
  std::string stderr_text;
  double wall_s = 0.0;
};

/// Runs griplab with `args` in a child with RLIMIT_AS; kills it after kWallLimit.
Outcome run_bounded(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit as{kAddressSpace, kAddressSpace};
    setrlimit(RLIMIT_AS, &as);
    if (!freopen(err.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(127);
    std::vector<std::string> all = {kGriplab.string()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(kGriplab.c_str(), argv.data());
    _exit(127);
  }
  Outcome o;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() - start > kWallLimit) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  o.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  o.stderr_text = read_file(err);
  return o;
}

class AdversarialInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("griplab-adversarial-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }

  /// The case must be refused with exit 2, naming `named` in its message, within the limits.
  void expect_refused(const std::vector<std::string>& args, const std::string& named) {
    const Outcome o = run_bounded(args, dir_);
    std::string line;
    for (const auto& a : args) line += a + " ";
    SCOPED_TRACE(line);
    EXPECT_EQ(o.exit_code, 2) << o.stderr_text;
    EXPECT_NE(o.stderr_text.find(named), std::string::npos) << o.stderr_text;
    EXPECT_LT(o.wall_s, 10.0);
    ++cases_;
  }

  /// A mesh case, through both `check` and `run` of critical_mu.
  void expect_mesh_refused(const fs::path& mesh, const std::string& scale = "0.05") {
    for (const char* command : {"check", "run"}) {
      std::vector<std::string> args = {command, "critical_mu", "--set", "object.mesh=" + mesh.string(),
                                       "--set", "object.scale=" + scale};
      if (std::string(command) == "run") {
        args.insert(args.end(), {"--quiet", "--out", (dir_ / "run").string()});
      }
      expect_refused(args, mesh.filename().string());
      EXPECT_FALSE(fs::exists(dir_ / "run" / "trials.csv")) << "a trial ran";
    }
  }

  fs::path dir_;
  int cases_ = 0;
};

const std::string kTetrahedron = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
const std::string kTetrahedronFaces = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST_F(AdversarialInputs, MeshesFailAtLoad) {
  expect_mesh_refused(dir_ / "missing.obj");
  expect_mesh_refused(write("empty.obj", ""));
  expect_mesh_refused(write("comment.obj", "# nothing here\n"));
  expect_mesh_refused(write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n" + kTetrahedronFaces));
  expect_mesh_refused(write("inf.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n" + kTetrahedronFaces));
  expect_mesh_refused(write("huge_coord.obj", "v 1e308 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n" + kTetrahedronFaces));
  expect_mesh_refused(write("colinear.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"));
  expect_mesh_refused(write("single.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  expect_mesh_refused(write("planar.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\nf 1 3 2\nf 2 3 4\n"));
  expect_mesh_refused(write("bad_index.obj", kTetrahedron + "f 1 2 9\n"));
  std::string stl_header(80, '\0');
  const auto count = [](std::uint32_t n) { return std::string(reinterpret_cast<const char*>(&n), 4); };
  expect_mesh_refused(write("truncated.stl", stl_header + count(12) + std::string(3 * 50, '\0')));
  expect_mesh_refused(write("claims_1e9.stl", stl_header + count(1000000000) + std::string(50, '\0')));
  expect_mesh_refused(write("text.stl", "this is not a mesh\n"));
  fs::create_directories(dir_ / "folder.obj");
  expect_mesh_refused(dir_ / "folder.obj");
  expect_mesh_refused(write("no_extension", kTetrahedron + kTetrahedronFaces));
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 100000000000\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n0 0 0\n";
  expect_mesh_refused(write("claims_1e11.ply", ply));
  std::string broken = ply;
  broken.replace(broken.find("end_header"), 10, "end_headr");
  expect_mesh_refused(write("no_end_header.ply", broken));
  const fs::path tetra = write("tetra.obj", kTetrahedron + kTetrahedronFaces);
  expect_mesh_refused(tetra, "1e-6");  // 1 um across
  expect_mesh_refused(tetra, "100");   // 100 m across
  std::cout << "[adversarial] mesh cases refused: " << cases_ << "\n";
}

TEST_F(AdversarialInputs, NumbersAndSizes) {
  const std::vector<std::string> run = {"run", "critical_mu", "--quiet", "--out", (dir_ / "r").string()};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  for (const char* seed : {"-5", "18446744073709551616", "1.5", "1e3", "0x10"}) {
    expect_refused(with({"--seed", seed}), std::string("--seed ") + seed);
  }
  for (const char* trials : {"0", "-1", "2.5"}) {
    expect_refused(with({"--trials", trials}), std::string("--trials ") + trials);
  }
  for (const char* shard : {"0.5/2", "0x/2y", "1e0/2", "0/2/3", "2/2", "/2", "1/"}) {
    expect_refused(with({"--shard", shard}), std::string("--shard ") + shard);
  }
  expect_refused({"check", "critical_mu", "--set", "experiment.trials_per_group=6148914691236517206"},
                 "experiment.max_trials");
  expect_refused({"check", "critical_mu", "--set", "experiment.trials_per_group=99999999999999999999"},
                 "experiment.trials_per_group");
  expect_refused({"check", "critical_mu", "--set", "protocol.hold_s=1e308"}, "protocol.max_sim_s");
  expect_refused({"check", "critical_mu", "--set", "protocol.lift_s=1e308"}, "protocol.max_sim_s");
  expect_refused({"check", "critical_mu", "--set", "world.time_step_s=1e-9"}, "protocol.max_steps");
  expect_refused({"check", "kl_sweep", "--set", "policy.tau_s=1e308"}, "policy.tau_s = 1e+308");
  const fs::path fine_step = write("fine_step.toml",
                                   "[object]\nshape = \"box\"\nsize_m = [0.05, 0.05, 0.05]\n"
                                   "[policy]\nname = \"open_loop\"\n"
                                   "[sweep]\n\"object.mu\" = { start = 0.1, stop = 1.0, step = 1e-12 }\n");
  expect_refused({"check", fine_step.string()}, "per axis");
  std::string grid = "[object]\nshape = \"box\"\nsize_m = [0.05, 0.05, 0.05]\n[policy]\nname = "
                     "\"open_loop\"\n[sweep]\n";
  for (const char* key : {"object.mu", "object.mass_kg", "object.mu_table"}) {
    grid += std::string("\"") + key + "\" = { start = 0.1, stop = 1.0989, step = 0.0001 }\n";
  }
  expect_refused({"check", write("big_grid.toml", grid).string()}, "experiment.max_groups");
  const std::string box = "[object]\nshape = \"box\"\nsize_m = [0.05, 0.05, 0.05]\n[policy]\n"
                          "name = \"open_loop\"\n[random]\n";
  expect_refused({"check", write("mu_support.toml", box + "\"object.mu\" = { uniform = [-1, 9] }\n").string()},
                 "[random] object.mu");
  expect_refused({"check", write("two_kinds.toml",
                                 box + "\"object.mass_kg\" = { uniform = [0.1, 0.2], relative = 0.05 }\n")
                               .string()},
                 "exactly one of");
  std::cout << "[adversarial] number and size cases refused: " << cases_ << "\n";
}

TEST_F(AdversarialInputs, GraspSourcesAndTheirSettings) {
  expect_refused({"check", "critical_mu", "--set", "grasp.source=card"}, "grasp.source");
  expect_refused({"check", "critical_mu", "--set", "object.mesh="}, "object.mesh");
  expect_refused({"check", "leap_static_hold", "--set", "grasp.source=card"}, "scene.palm_pose");
  expect_refused({"check", "leap_static_hold", "--set", "scene.palm_pose=[0, 0, 0.1, 0, 0, 0]"}, "grasp.source");
  expect_refused({"check", "leap_static_hold", "--set", "grasp.source=camera"}, "grasp.source");
  expect_refused({"check", "grasp_prediction", "--set", "camera.distance_m=0.2"}, "camera.distance_m = 0.2");
  expect_refused({"check", "grasp_prediction", "--set", "camera.elevation_rad=-1"}, "camera.elevation_rad = -1");
  expect_refused({"check", "grasp_prediction", "--set", "grasp.directions=1"}, "grasp.directions = 1");
  expect_refused({"check", "grasp_prediction", "--set", "grasp.directions=100000000"}, "grasp.directions");
  expect_refused({"check", "grasp_prediction", "--set", "grasp.tilts_rad=[]"}, "grasp.tilts_rad");
  expect_refused({"check", "grasp_prediction", "--set", "grasp.margin_m=1"}, "grasp.margin_m = 1");
}

TEST_F(AdversarialInputs, SynergyPlaceHandoverAndLeagueSettings) {
  expect_refused({"check", "syn_pick_place", "--set", "grasp.synergy=fist"}, "grasp.synergy = \"fist\"");
  expect_refused({"check", "syn_pick_place", "--set", "policy.K_m_per_N=-1"}, "policy.K_m_per_N = -1");
  expect_refused({"check", "syn_pick_place", "--set", "protocol.place_s=1e9"}, "protocol.place_s");
  expect_refused({"check", "critical_mu", "--set", "protocol.place_s=2"}, "protocol.place_s");
  expect_refused({"check", "syn_handover", "--set", "protocol.receiver_up=3"}, "protocol.receiver_up = 3");
  expect_refused({"check", "syn_handover", "--set", "protocol.receiver_start_s=100"}, "protocol.receiver_start_s");
  const std::string egg = "[experiment]\ntrials_per_group = 1\n[object]\ncard = \"egg\"\n";
  expect_refused({"check", write("linked_without_value.toml",
                                 egg + "[sweep]\n\"policy.name\" = [{ name = \"open_loop\" }]\n").string()},
                 "linked axis value");
  expect_refused({"check", write("paired_not_swept.toml",
                                 "[experiment]\ntrials_per_group = 1\npaired_axes = [\"object.mu\"]\n[object]\n"
                                 "card = \"egg\"\n[sweep]\n\"policy.name\" = [\"open_loop\", \"proportional\"]\n")
                             .string()},
                 "experiment.paired_axes");
  expect_refused({"check", write("bad_families.toml", egg + "[report]\nfamilies = \"fragile egg\"\n").string()},
                 "report.families");
}

TEST_F(AdversarialInputs, FilesAndTheCommandLine) {
  expect_refused({"check", write("empty.toml", "").string()}, "empty.toml");
  expect_refused({"check", dir_.string()}, dir_.filename().string());
  expect_refused({"frobnicate"}, "frobnicate");
  expect_refused({"run"}, "experiment");
  expect_refused({"run", "critical_mu", "--no-such-flag"}, "--no-such-flag");
  for (const std::vector<std::string>& ok : {std::vector<std::string>{}, {"help"}, {"--version"}}) {
    const Outcome o = run_bounded(ok, dir_);
    EXPECT_EQ(o.exit_code, 0) << o.stderr_text;
  }
  // Run directories that cannot be: a symlink loop, an over-long name.
  fs::create_directory_symlink(dir_ / "loop_b", dir_ / "loop_a");
  fs::create_directory_symlink(dir_ / "loop_a", dir_ / "loop_b");
  expect_refused({"run", "critical_mu", "--quiet", "--out", (dir_ / "loop_a" / "x").string()},
                 "--out");
  expect_refused({"run", "critical_mu", "--quiet", "--out", (dir_ / std::string(300, 'a')).string()},
                 "--out");
  // A run directory whose store is not a griplab store.
  fs::create_directories(dir_ / "not_a_store");
  write("not_a_store/results.sqlite", "this is not a database, not even close to one\n");
  expect_refused({"run", "critical_mu", "--quiet", "--resume", "--out", (dir_ / "not_a_store").string()},
                 "not a griplab result store");
  std::cout << "[adversarial] file and command-line cases refused: " << cases_ << "\n";
}

// SIGTERM (Slurm, `timeout`) stops like SIGINT: the running trials are recorded, reports
// written, exit 143; --resume then finishes with the rows of an uninterrupted run.
TEST_F(AdversarialInputs, SigtermStopsGracefullyAndResumesToTheSameRows) {
  const std::string stopped = (dir_ / "stopped").string();
  const std::string clean = (dir_ / "clean").string();
  const std::vector<std::string> base = {"run", "critical_mu", "--jobs", "2", "--quiet"};
  std::vector<std::string> args = {kGriplab.string()};
  args.insert(args.end(), base.begin(), base.end());
  args.insert(args.end(), {"--out", stopped});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, kGriplab.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_TRUE(fs::exists(fs::path(stopped) / "summary.md"));
  std::vector<std::string> resume = base;
  resume.insert(resume.end(), {"--out", stopped, "--resume"});
  EXPECT_EQ(run_griplab(resume), 0);
  std::vector<std::string> fresh = base;
  fresh.insert(fresh.end(), {"--out", clean});
  EXPECT_EQ(run_griplab(fresh), 0);
  EXPECT_EQ(without_column(read_file(fs::path(stopped) / "trials.csv"), "wall_s"),
            without_column(read_file(fs::path(clean) / "trials.csv"), "wall_s"));
}

}  // namespace
}  // namespace griplab::experiments::test
