#include "keypose/evaluation/category_summary.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace keypose {

CategorySummary summarize_by_category(std::span<const TrialF> results, std::size_t setting_count) {
  CategorySummary s;
  std::vector<std::vector<double>> sums;
  std::vector<std::vector<std::size_t>> counts;
  for (const TrialF& r : results) {
    assert(r.setting < setting_count);
    auto it = std::find(s.categories.begin(), s.categories.end(), r.category);
    const std::size_t c = static_cast<std::size_t>(it - s.categories.begin());
    if (it == s.categories.end()) {
      s.categories.push_back(r.category);
      sums.emplace_back(setting_count, 0.0);
      counts.emplace_back(setting_count, 0);
    }
    sums[c][r.setting] += r.f_measure;
    counts[c][r.setting] += 1;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.mean_f.assign(s.categories.size(), std::vector<double>(setting_count, nan));
  s.trial_counts.assign(s.categories.size(), 0);
  s.mean_of_category_means.assign(setting_count, nan);
  for (std::size_t k = 0; k < setting_count; ++k) {
    double total = 0;
    std::size_t n = 0;
    for (std::size_t c = 0; c < s.categories.size(); ++c) {
      s.trial_counts[c] = std::max(s.trial_counts[c], counts[c][k]);
      if (counts[c][k] == 0) continue;
      s.mean_f[c][k] = sums[c][k] / static_cast<double>(counts[c][k]);
      total += s.mean_f[c][k];
      ++n;
    }
    if (n > 0) s.mean_of_category_means[k] = total / static_cast<double>(n);
  }
  return s;
}

}  // namespace keypose
