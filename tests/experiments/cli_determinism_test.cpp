// Determinism through the real command line (SPEC §2, STYLE habit 8): `griplab run` of the
// same experiment with --jobs 1, 2 and 8 writes byte-identical trials.csv, except wall_s.
// Spawns the built griplab binary on the real smoke experiment (mesh objects, per-trial random
// mass, sensor noise, the load-grip filter) with 4 trials per group, more trials than threads.

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const fs::path kGriplab = fs::path(GRIPLAB_BINARY_DIR) / "griplab";

/// Runs griplab with `args` and returns its exit status (-1 if it did not exit normally).
int run_griplab(const std::vector<std::string>& args) {
  std::vector<std::string> all = {kGriplab.string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, kGriplab.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The CSV `text` (RFC 4180: fields may be quoted, with "" for a quote, and hold commas or
/// newlines) with the column named `column` in the header removed; everything else, quoting
/// included, is kept byte for byte. Empty if there is no such column.
std::string without_column(std::string_view text, std::string_view column) {
  // Split into records of raw fields.
  std::vector<std::vector<std::string>> records(1);
  std::string field;
  bool quoted = false;
  for (const char c : text) {
    if (c == '"') quoted = !quoted;  // a doubled quote toggles twice
    if (!quoted && c == ',') {
      records.back().push_back(std::move(field));
      field.clear();
    } else if (!quoted && c == '\n') {
      records.back().push_back(std::move(field));
      field.clear();
      records.emplace_back();
    } else {
      field += c;
    }
  }
  if (!field.empty() || !records.back().empty()) records.back().push_back(std::move(field));
  if (records.back().empty()) records.pop_back();

  std::size_t drop = 0;
  while (drop < records.front().size() && records.front()[drop] != column) ++drop;
  if (drop == records.front().size()) return {};
  std::string out;
  for (const std::vector<std::string>& record : records) {
    for (std::size_t i = 0; i < record.size(); ++i) {
      if (i == drop) continue;
      if (!out.empty() && out.back() != '\n') out += ',';
      out += record[i];
    }
    out += '\n';
  }
  return out;
}

TEST(CsvWithoutColumn, DropsOneColumnAndKeepsQuotedFields) {
  const std::string csv = "a,wall_s,b\n1,0.5,\"x, \"\"y\"\"\nz\"\n2,0.25,\n";
  EXPECT_EQ(without_column(csv, "wall_s"), "a,b\n1,\"x, \"\"y\"\"\nz\"\n2,\n");
  EXPECT_EQ(without_column(csv, "nope"), "");
}

/// A fresh directory under the build tree, removed at the end of the test.
class TempDir final {
 public:
  TempDir() : path_(fs::path(GRIPLAB_BINARY_DIR) / "test_tmp" / "cli_determinism") {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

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
