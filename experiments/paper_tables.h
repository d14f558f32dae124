#pragma once
// Tables in a paper's layout, appended to summary.md by experiments that ask for one
// (`[report] table = "..."` in the experiment file).
//
//   "bands"  LGC Table I: per object and value of `[report] key`, the counts of slip / safe
//            / damage, then the paper's band table: consecutive values with the same result
//            merged into one "lo-hi | result" row. A value's result is "all slip" when every
//            trial of every object slipped, "all safe" when every trial held, otherwise the
//            objects damaged in most of their trials ("muffin damage"), else "mixed".
//   "league" a league of policies (league_report.h): league.md beside summary.md, not here;
//            its trials also measure their grasp time.

#include "experiments/report_writers.h"

#include <string>

namespace griplab::experiments {

enum class PaperTable { none, bands, league };

/// Markdown of `table` for `summary`, keyed by the swept parameter `key`. Empty for `none`.
/// Throws InputError if `key` is not a numeric swept key.
[[nodiscard]] std::string paper_table_markdown(const SweepSummary& summary, PaperTable table,
                                               const std::string& key);

}  // namespace griplab::experiments
