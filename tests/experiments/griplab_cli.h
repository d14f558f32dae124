#pragma once
// Helpers for the tests that run the built griplab command line: spawning it, and comparing
// trials.csv without its one non-deterministic column (wall_s).

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

extern char** environ;

namespace griplab::experiments::test {

inline const std::filesystem::path kGriplab = std::filesystem::path(GRIPLAB_BINARY_DIR) / "griplab";

/// Runs griplab with `args` and returns its exit status (-1 if it did not exit normally).
inline int run_griplab(const std::vector<std::string>& args) {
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

/// The CSV `text` (RFC 4180: fields may be quoted, with "" for a quote, and hold commas or
/// newlines) with the column named `column` in the header removed; everything else, quoting
/// included, is kept byte for byte. Empty if there is no such column.
inline std::string without_column(std::string_view text, std::string_view column) {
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

}  // namespace griplab::experiments::test
