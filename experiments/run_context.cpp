#include "experiments/run_context.h"

#include <unistd.h>

#include "griplab_git_sha.h"  // generated at build time: GRIPLAB_GIT_SHA

#include <algorithm>
#include <array>
#include <ctime>
#include <sstream>
#include <utility>

#ifndef GRIPLAB_VERSION
#define GRIPLAB_VERSION "unknown"
#endif
#ifndef GRIPLAB_BUILD_TYPE
#define GRIPLAB_BUILD_TYPE "unknown"
#endif

namespace griplab::experiments {
namespace {

std::string host_name() {
  std::array<char, 256> buffer{};
  if (gethostname(buffer.data(), buffer.size() - 1) != 0) return "unknown";
  return buffer.data();
}

/// The context's one-line fields as (label, value) pairs, in output order.
std::array<std::pair<std::string_view, std::string>, 6> labelled_fields(const RunContext& c) {
  return {{{"griplab", c.griplab_version},
           {"git sha", c.git_sha},
           {"build type", c.build_type},
           {"date (UTC)", c.date_utc},
           {"host", c.host},
           {"master seed", std::to_string(c.master_seed)}}};
}

}  // namespace

std::string format_utc_iso8601(std::chrono::system_clock::time_point time) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  std::array<char, 32> buffer{};
  const std::size_t length = std::strftime(buffer.data(), buffer.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return {buffer.data(), length};
}

RunContext make_run_context(std::uint64_t master_seed, std::string experiment_text) {
  RunContext context;
  context.griplab_version = GRIPLAB_VERSION;
  context.git_sha = GRIPLAB_GIT_SHA;
  context.build_type = GRIPLAB_BUILD_TYPE;
  context.date_utc = format_utc_iso8601(std::chrono::system_clock::now());
  context.host = host_name();
  context.master_seed = master_seed;
  context.experiment_text = std::move(experiment_text);
  return context;
}

std::string context_comment(const RunContext& context, std::string_view prefix,
                            bool with_experiment) {
  std::string out;
  for (const auto& [label, value] : labelled_fields(context)) {
    out.append(prefix).append(label).append(": ").append(value).append("\n");
  }
  if (with_experiment) {
    out.append(prefix).append("experiment:\n");
    std::istringstream lines(context.experiment_text);
    for (std::string line; std::getline(lines, line);) {
      out.append(prefix).append("  ").append(line).append("\n");
    }
  }
  return out;
}

std::string context_markdown(const RunContext& context) {
  std::string out;
  for (const auto& [label, value] : labelled_fields(context)) {
    out.append("- ").append(label).append(": `").append(value).append("`\n");
  }
  // A fence longer than any backtick run in the text keeps the block closed.
  std::size_t longest_run = 0;
  std::size_t run = 0;
  for (const char ch : context.experiment_text) {
    run = ch == '`' ? run + 1 : 0;
    longest_run = std::max(longest_run, run);
  }
  const std::string fence(std::max<std::size_t>(3, longest_run + 1), '`');
  out.append("\nExperiment (resolved):\n\n").append(fence).append("toml\n");
  out.append(context.experiment_text);
  if (!context.experiment_text.empty() && context.experiment_text.back() != '\n') out += '\n';
  out.append(fence).append("\n");
  return out;
}

}  // namespace griplab::experiments
