#pragma once
// File helpers shared by the experiments tests: a per-test temporary directory and reading a
// whole file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace griplab::experiments::test {

/// build/test_tmp/<suite>_<test>, emptied on creation and removed on destruction.
class TempDir final {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(GRIPLAB_BINARY_DIR) / "test_tmp" /
            (std::string(info->test_suite_name()) + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() { std::filesystem::remove_all(path_); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The whole content of `file` ("" if it cannot be read).
inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes `text` as `dir`/e.toml and returns its path.
inline std::filesystem::path write_experiment_file(const TempDir& dir, const std::string& text) {
  const auto path = dir.path() / "e.toml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace griplab::experiments::test
