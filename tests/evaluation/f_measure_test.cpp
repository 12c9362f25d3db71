#include "keypose/evaluation/f_measure.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(FMeasure, HandComputed) {
  // Truths every 40 frames (tolerance 10); keyposes: 2 within 10 frames, one 12 off, one extra.
  const std::vector<double> truth = {40, 80, 120, 160};
  const std::vector<double> extracted = {35, 88, 132, 200};
  const KeyposeScore s = score_keyposes(extracted, truth, {});
  EXPECT_EQ(s.counts.matched, 2u);
  EXPECT_DOUBLE_EQ(s.counts.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.counts.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.counts.f_measure, 0.5);
  ASSERT_EQ(s.tolerance_frames.size(), 4u);
  EXPECT_DOUBLE_EQ(s.tolerance_frames[0], 10.0);
}

TEST(FMeasure, PrecisionAndRecallDiffer) {
  // 3 of 5 keyposes match 3 of 4 truths: P = 0.6, R = 0.75, F = 2*0.45/1.35 = 2/3.
  const PrecisionRecall r = precision_recall(5, 4, 3);
  EXPECT_DOUBLE_EQ(r.precision, 0.6);
  EXPECT_DOUBLE_EQ(r.recall, 0.75);
  EXPECT_NEAR(r.f_measure, 2.0 / 3.0, 1e-15);
}

TEST(FMeasure, NothingExtractedScoresZero) {
  const std::vector<double> truth = {10, 20};
  const KeyposeScore s = score_keyposes({}, truth, {});
  EXPECT_EQ(s.counts.extracted, 0u);
  EXPECT_EQ(s.counts.precision, 0.0);
  EXPECT_EQ(s.counts.recall, 0.0);
  EXPECT_EQ(s.counts.f_measure, 0.0);
}

TEST(FMeasure, NoTruthScoresZero) {
  const PrecisionRecall r = precision_recall(3, 0, 0);
  EXPECT_EQ(r.precision, 0.0);
  EXPECT_EQ(r.recall, 0.0);
  EXPECT_EQ(r.f_measure, 0.0);
}

TEST(FMeasure, SingleTruthUsesTheFallbackInterval) {
  // One truth at 100, duration 80 frames: tolerance 20. 115 matches, 125 does not.
  const std::vector<double> truth = {100};
  ToleranceOptions o;
  o.single_keypose_interval_frames = 80;
  EXPECT_EQ(score_keyposes(std::vector<double>{115}, truth, o).counts.matched, 1u);
  EXPECT_EQ(score_keyposes(std::vector<double>{125}, truth, o).counts.matched, 0u);
  const KeyposeScore s = score_keyposes(std::vector<double>{30, 115}, truth, o);
  EXPECT_DOUBLE_EQ(s.counts.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.counts.recall, 1.0);
  EXPECT_NEAR(s.counts.f_measure, 2.0 / 3.0, 1e-15);
}

TEST(FMeasure, LocalRuleCanDifferFromMeanRule) {
  // Truths 0, 10, 100: mean interval 50 (tol 12.5); local tolerances 2.5, 2.5, 22.5.
  // Keypose 6 matches truth 0 or 10 under the mean rule, neither under the local rule;
  // keypose 120 matches 100 only under the local rule.
  const std::vector<double> truth = {0, 10, 100};
  const std::vector<double> extracted = {6, 120};
  EXPECT_EQ(score_keyposes(extracted, truth, {}).counts.matched, 1u);
  ToleranceOptions local;
  local.rule = IntervalRule::local;
  const KeyposeScore s = score_keyposes(extracted, truth, local);
  ASSERT_EQ(s.counts.matched, 1u);
  EXPECT_EQ(s.pairs[0].truth, 2u);
}

}  // namespace
}  // namespace keypose
