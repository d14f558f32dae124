#include "experiments/release_report.h"

#include "experiments/number_format.h"
#include "experiments/release_watch.h"
#include "experiments/report_writers.h"
#include "experiments/statistics.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

namespace griplab::experiments {
namespace {

/// Column of measure `key` in the store's rows, if it has one.
std::optional<std::size_t> measure_column(const StoreMeta& meta, const std::string& key) {
  const auto it = std::find(meta.measure_keys.begin(), meta.measure_keys.end(), key);
  if (it == meta.measure_keys.end()) return std::nullopt;
  return static_cast<std::size_t>(it - meta.measure_keys.begin());
}

bool simulated(const TrialRow& row) {
  return row.outcome != engine::Outcome::invalid && row.outcome != engine::Outcome::no_grasp;
}

/// "k / n = p % [lo, hi]".
std::string share(std::uint64_t k, std::uint64_t n) {
  const double rate = n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0;
  return std::to_string(k) + " / " + std::to_string(n) + " = " + rate_with_ci(rate, wilson_interval(k, n));
}

std::string place_section(const ResultStore& store, const std::vector<std::size_t>& col) {
  std::uint64_t n = 0, false_releases = 0, prompt = 0, carried = 0, free = 0;
  std::vector<double> delays_s;
  RunningStats slip_mm, peak_N;
  store.for_each_row([&](const TrialRow& row) {
    if (!simulated(row)) return;
    const std::vector<double>& m = row.metrics.measures;
    ++n;
    const double delay_s = m[col[1]];
    false_releases += m[col[2]] == 1.0 ? 1 : 0;
    free += m[col[3]] == 1.0 ? 1 : 0;
    if (std::isfinite(delay_s)) delays_s.push_back(delay_s);
    prompt += std::isfinite(delay_s) && delay_s >= 0.0 && delay_s <= kPromptRelease_s ? 1 : 0;
    const bool dropped = row.metrics.slipped;
    carried += dropped ? 0 : 1;
    slip_mm.add(row.metrics.slip_mm);
    peak_N.add(row.metrics.peak_contact_N);
  });
  std::ostringstream os;
  os << "\n## Place and release\n\n| quantity | value |\n|---|---|\n";
  os << "| trials simulated | " << n << " |\n";
  os << "| false releases (before the support contact) | " << share(false_releases, n) << " |\n";
  os << "| released within " << format_number(kPromptRelease_s) << " s of the support contact | " << share(prompt, n)
     << " |\n";
  os << "| carried without a drop | " << share(carried, n) << " |\n";
  os << "| fingers free at the end | " << share(free, n) << " |\n";
  const double largest_delay_s = delays_s.empty() ? std::nan("") : *std::max_element(delays_s.begin(), delays_s.end());
  os << "| release delay after the support contact, median / largest (s) | " << format_fixed(median(delays_s), 3)
     << " / " << format_fixed(largest_delay_s, 3) << " |\n";
  os << "| slip during lift and transport, mean / largest (mm) | " << format_fixed(slip_mm.mean(), 2) << " / "
     << format_fixed(slip_mm.max(), 1) << " |\n";
  os << "| peak fingertip force, mean / largest (N) | " << format_fixed(peak_N.mean(), 2) << " / "
     << format_fixed(peak_N.max(), 2) << " |\n";
  return os.str();
}

std::string handover_section(const ResultStore& store, const std::vector<std::size_t>& col) {
  struct Region {
    const char* name;
    std::uint64_t pulls = 0;
    std::uint64_t released = 0;
  };
  Region regions[] = {{"within 90 deg of gravity (no release wanted)"},
                      {"more than 90 deg from gravity, larger than the weight"},
                      {"  of these, upward part larger than the weight"},
                      {"  of these, upward part smaller than the weight"},
                      {"more than 90 deg from gravity, smaller than the weight"}};
  store.for_each_row([&](const TrialRow& row) {
    if (!simulated(row)) return;
    const std::vector<double>& m = row.metrics.measures;
    const double angle_rad = m[col[0]] * std::acos(-1.0) / 180.0;
    const double weights = m[col[1]];
    const bool released = m[col[2]] == 1.0;
    const auto count = [&](Region& r) {
      ++r.pulls;
      r.released += released ? 1 : 0;
    };
    if (angle_rad <= std::acos(-1.0) / 2) {
      count(regions[0]);
    } else if (weights > 1.0) {
      count(regions[1]);
      count(-std::cos(angle_rad) * weights > 1.0 ? regions[2] : regions[3]);
    } else {
      count(regions[4]);
    }
  });
  std::ostringstream os;
  os << "\n## Handover\n\n| pull | released |\n|---|---|\n";
  for (const Region& r : regions) os << "| " << r.name << " | " << share(r.released, r.pulls) << " |\n";
  return os.str();
}

}  // namespace

std::string release_report_markdown(const ResultStore& store) {
  const StoreMeta& meta = store.meta();
  std::string out;
  std::vector<std::size_t> place, handover;
  for (const std::string& key : kPlaceMeasureKeys) {
    if (const auto c = measure_column(meta, key)) place.push_back(*c);
  }
  for (const std::string& key : kHandoverMeasureKeys) {
    if (const auto c = measure_column(meta, key)) handover.push_back(*c);
  }
  if (place.size() == kPlaceMeasureKeys.size()) out += place_section(store, place);
  if (handover.size() == kHandoverMeasureKeys.size()) out += handover_section(store, handover);
  return out;
}

}  // namespace griplab::experiments
