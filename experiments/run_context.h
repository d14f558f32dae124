#pragma once
// The context block that heads every output of a run (SPEC §6, STYLE "every output starts with
// a context block"): which build made it, when, where, from which seed and experiment text.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace griplab::experiments {

struct RunContext {
  std::string griplab_version;  ///< project version, e.g. "0.1.0"
  std::string git_sha;          ///< short commit of the build, "unknown" outside a git checkout
  std::string build_type;       ///< CMake build type, e.g. "Release"
  std::string date_utc;         ///< when the outputs were written, ISO-8601 UTC "2024-05-01T12:34:56Z"
  std::string host;             ///< host name of the machine that wrote the outputs
  std::uint64_t master_seed = 0;
  std::string experiment_text;  ///< the resolved experiment file (after --set overrides)
};

/// The context of this build on this host, dated now.
[[nodiscard]] RunContext make_run_context(std::uint64_t master_seed, std::string experiment_text);

/// `time` as ISO-8601 UTC with whole seconds: "2024-05-01T12:34:56Z".
[[nodiscard]] std::string format_utc_iso8601(std::chrono::system_clock::time_point time);

/// The context as comment lines, each starting with `prefix` (e.g. "# " for gnuplot files).
/// The experiment text is included, one comment line per line, when `with_experiment` is true.
[[nodiscard]] std::string context_comment(const RunContext& context, std::string_view prefix,
                                          bool with_experiment);

/// The context as a Markdown block: a bullet list, then the experiment text in a code fence.
[[nodiscard]] std::string context_markdown(const RunContext& context);

}  // namespace griplab::experiments
