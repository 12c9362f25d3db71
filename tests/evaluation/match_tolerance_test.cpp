#include "keypose/evaluation/match_tolerance.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(MatchTolerance, MeanRuleIsAQuarterOfTheMeanSpacing) {
  const std::vector<double> truth = {10, 30, 90};  // spacings 20 and 60, mean 40
  const std::vector<double> tol = match_tolerances(truth, {});
  ASSERT_EQ(tol.size(), 3u);
  for (double t : tol) EXPECT_DOUBLE_EQ(t, 10.0);
}

TEST(MatchTolerance, LocalRuleUsesTheNearestNeighbour) {
  const std::vector<double> truth = {10, 30, 90};
  ToleranceOptions o;
  o.rule = IntervalRule::local;
  const std::vector<double> tol = match_tolerances(truth, o);
  ASSERT_EQ(tol.size(), 3u);
  EXPECT_DOUBLE_EQ(tol[0], 5.0);   // only neighbour 20 away
  EXPECT_DOUBLE_EQ(tol[1], 5.0);   // min(20, 60) / 4
  EXPECT_DOUBLE_EQ(tol[2], 15.0);  // only neighbour 60 away
}

TEST(MatchTolerance, OneTruthFallsBackToTheGivenDuration) {
  const std::vector<double> truth = {50};
  for (IntervalRule rule : {IntervalRule::mean, IntervalRule::local}) {
    ToleranceOptions o;
    o.rule = rule;
    o.single_keypose_interval_frames = 200;
    const std::vector<double> tol = match_tolerances(truth, o);
    ASSERT_EQ(tol.size(), 1u);
    EXPECT_DOUBLE_EQ(tol[0], 50.0) << to_string(rule);
  }
}

TEST(MatchTolerance, NoTruthNoTolerance) { EXPECT_TRUE(match_tolerances({}, {}).empty()); }

TEST(MatchTolerance, WindowEndsNeverDecrease) {
  // The property the matching's exactness rests on, for irregular spacings.
  const std::vector<double> truth = {0, 1, 2, 40, 41, 100, 103, 180};
  for (IntervalRule rule : {IntervalRule::mean, IntervalRule::local}) {
    ToleranceOptions o;
    o.rule = rule;
    const std::vector<double> tol = match_tolerances(truth, o);
    for (std::size_t i = 1; i < truth.size(); ++i) {
      EXPECT_LE(truth[i - 1] - tol[i - 1], truth[i] - tol[i]) << to_string(rule) << " " << i;
      EXPECT_LE(truth[i - 1] + tol[i - 1], truth[i] + tol[i]) << to_string(rule) << " " << i;
    }
  }
}

}  // namespace
}  // namespace keypose
