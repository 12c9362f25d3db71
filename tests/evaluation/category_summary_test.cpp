#include "keypose/evaluation/category_summary.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(CategorySummary, MeanOfCategoryMeansWeighsCategoriesEqually) {
  // walk: three trials, run: one. Setting 0: walk 0.2, 0.4, 0.6 (mean 0.4), run 1.0 -> 0.7.
  // A mean over trials would give 0.55.
  const std::vector<TrialF> r = {
      {"walk", 0, 0.2}, {"walk", 0, 0.4}, {"walk", 0, 0.6}, {"run", 0, 1.0},
      {"walk", 1, 0.0}, {"walk", 1, 0.0}, {"walk", 1, 0.3}, {"run", 1, 0.5},
  };
  const CategorySummary s = summarize_by_category(r, 2);
  ASSERT_EQ(s.categories, (std::vector<std::string>{"walk", "run"}));
  EXPECT_EQ(s.trial_counts, (std::vector<std::size_t>{3, 1}));
  EXPECT_NEAR(s.mean_f[0][0], 0.4, 1e-15);
  EXPECT_NEAR(s.mean_f[1][0], 1.0, 1e-15);
  EXPECT_NEAR(s.mean_of_category_means[0], 0.7, 1e-15);
  EXPECT_NEAR(s.mean_f[0][1], 0.1, 1e-15);
  EXPECT_NEAR(s.mean_of_category_means[1], 0.3, 1e-15);
}

TEST(CategorySummary, MissingSettingIsNaNAndLeftOutOfTheMean) {
  const std::vector<TrialF> r = {{"walk", 0, 0.5}, {"run", 0, 0.7}, {"run", 1, 0.9}};
  const CategorySummary s = summarize_by_category(r, 2);
  EXPECT_TRUE(std::isnan(s.mean_f[0][1]));
  EXPECT_NEAR(s.mean_of_category_means[1], 0.9, 1e-15);
  EXPECT_NEAR(s.mean_of_category_means[0], 0.6, 1e-15);
}

}  // namespace
}  // namespace keypose
