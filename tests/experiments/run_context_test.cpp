#include "experiments/run_context.h"

#include <gtest/gtest.h>

#include <cctype>
#include <sstream>

namespace griplab::experiments {
namespace {

TEST(RunContext, Iso8601Utc) {
  using namespace std::chrono;
  EXPECT_EQ(format_utc_iso8601(system_clock::time_point{}), "1970-01-01T00:00:00Z");
  // 2024-02-29T23:59:59Z is 1709251199 s after the epoch.
  EXPECT_EQ(format_utc_iso8601(system_clock::time_point{seconds{1709251199}}), "2024-02-29T23:59:59Z");
}

TEST(RunContext, DescribesThisBuildAndHost) {
  const RunContext context = make_run_context(42, "[trials]\nper_group = 5\n");
  EXPECT_FALSE(context.griplab_version.empty());
  EXPECT_NE(context.griplab_version, "unknown");  // defined by the build
  EXPECT_FALSE(context.git_sha.empty());
  EXPECT_FALSE(context.build_type.empty());
  EXPECT_FALSE(context.host.empty());
  // Shape "YYYY-MM-DDThh:mm:ssZ": digits everywhere except the separators.
  const std::string shape = "dddd-dd-ddTdd:dd:ddZ";
  ASSERT_EQ(context.date_utc.size(), shape.size()) << context.date_utc;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (shape[i] == 'd') {
      EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(context.date_utc[i]))) << context.date_utc;
    } else {
      EXPECT_EQ(context.date_utc[i], shape[i]) << context.date_utc;
    }
  }
  EXPECT_EQ(context.master_seed, 42u);
  EXPECT_EQ(context.experiment_text, "[trials]\nper_group = 5\n");
}

TEST(RunContext, CommentBlockPrefixesEveryLine) {
  const RunContext context = make_run_context(7, "a = 1\nb = 2");
  const std::string block = context_comment(context, "# ", /*with_experiment=*/true);
  std::istringstream lines(block);
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) EXPECT_EQ(line.rfind("# ", 0), 0u) << line;
  EXPECT_GE(count, 9);
  EXPECT_NE(block.find("# master seed: 7\n"), std::string::npos);
  EXPECT_NE(block.find("#   b = 2\n"), std::string::npos);
  EXPECT_EQ(context_comment(context, "# ", false).find("a = 1"), std::string::npos);
}

TEST(RunContext, MarkdownFenceOutlastsBackticksInTheText) {
  const RunContext context = make_run_context(1, "note = \"````\"\n");
  const std::string block = context_markdown(context);
  EXPECT_NE(block.find("`````toml\nnote = \"````\"\n`````\n"), std::string::npos) << block;
  EXPECT_NE(block.find("- master seed: `1`"), std::string::npos);
}

}  // namespace
}  // namespace griplab::experiments
