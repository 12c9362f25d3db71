#include "keypose/methods/curve_simplification_method.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "methods/synthetic_motion.hpp"

namespace keypose {
namespace {

std::vector<double> random_pose(std::mt19937& rng, std::size_t dimension, double scale) {
  std::normal_distribution<double> n(0, scale);
  std::vector<double> p(dimension);
  for (double& c : p) c = n(rng);
  return p;
}

TEST(ChordDistance, SegmentClampsAtTheEndsTimeInterpolates) {
  // One point (3 coordinates) moving along x: A = 0, B = 4; a pose at x = 6, y = 3.
  const PoseTrajectory t = test::raw_trajectory({{0, 0, 0}, {6, 3, 0}, {1, 0, 0}, {4, 0, 0}});
  EXPECT_DOUBLE_EQ(chord_distance(t, 0, 3, 1, ChordDistance::segment), std::hypot(2.0, 3.0));  // nearest: B
  EXPECT_DOUBLE_EQ(chord_distance(t, 0, 3, 1, ChordDistance::time), std::hypot(6.0 - 4.0 / 3, 3.0));
  EXPECT_DOUBLE_EQ(chord_distance(t, 0, 3, 2, ChordDistance::segment), 0.0);  // on the segment
  EXPECT_DOUBLE_EQ(chord_distance(t, 0, 3, 2, ChordDistance::time), 8.0 / 3 - 1);
}

TEST(SimplifyPoseCurve, FindsTheBreakpointsOfAPiecewiseLinearTrajectory) {
  std::mt19937 rng(11);
  const std::vector<std::size_t> breaks = {0, 30, 55, 90, 91, 130};
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::vector<double>> vertices;
    for (std::size_t v = 0; v < breaks.size(); ++v) vertices.push_back(random_pose(rng, 48, 10));
    const PoseTrajectory t = test::raw_trajectory(test::piecewise_linear(vertices, breaks));
    for (ChordDistance d : {ChordDistance::segment, ChordDistance::time}) {
      EXPECT_EQ(simplify_pose_curve(t, 1e-6, d), breaks) << "trial " << trial << " " << to_string(d);
    }
  }
}

TEST(SimplifyPoseCurve, SplitsOnlyBeyondEpsilon) {
  // A straight trajectory but for pose 5, lifted off it by exactly 2 in one coordinate of one
  // of 2 points: RMS distance sqrt(4 / 2).
  std::vector<std::vector<double>> poses;
  for (int f = 0; f <= 10; ++f) poses.push_back({double(f), 0, 0, -double(f), 0, 0});
  poses[5][1] = 2;
  const PoseTrajectory t = test::raw_trajectory(poses);
  const double lift = std::sqrt(2.0);
  EXPECT_EQ(simplify_pose_curve(t, lift * 1.001, ChordDistance::segment), (std::vector<std::size_t>{0, 10}));
  EXPECT_EQ(simplify_pose_curve(t, lift * 0.999, ChordDistance::segment), (std::vector<std::size_t>{0, 5, 10}));
  EXPECT_EQ(simplify_pose_curve(test::raw_trajectory({poses[0]}), 0, ChordDistance::segment),
            (std::vector<std::size_t>{0}));
  EXPECT_TRUE(simplify_pose_curve(test::raw_trajectory({}), 0, ChordDistance::segment).empty());
}

TEST(CurveSimplificationMethod, FindsBreakpointsOfABodyThatTravels) {
  // Two arms swing piecewise-linearly (breakpoints at frames 40, 70, 100 of 140 kept frames)
  // while the whole body travels far and irregularly: the travel must not create keys.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shift(-1000, 1000);
  const test::Pose body = test::standing_body();
  const std::vector<std::size_t> breaks = {0, 40, 70, 100, 139};
  std::vector<std::vector<double>> offsets;
  for (std::size_t v = 0; v < breaks.size(); ++v) offsets.push_back(random_pose(rng, 48, 8));
  std::vector<test::Pose> frames = {test::scaled(body, 1.4)};  // a skipped first frame
  for (const std::vector<double>& o : test::piecewise_linear(offsets, breaks)) {
    test::Pose p(body);
    for (std::size_t c = 0; c < 48; ++c) p[c] += o[c];
    frames.push_back(test::transformed(p, Mat3::identity(), {shift(rng), shift(rng), shift(rng)}));
  }
  const MotionAnalysis a = test::synthetic_analysis(frames, 1.0 / 120, 1);
  auto m = make_method("simplify:epsilon=0.001");
  ASSERT_TRUE(m.ok()) << m.error().to_string();
  EXPECT_TRUE((*m)->needs_body_points());
  const auto k = (*m)->extract(a, {});
  ASSERT_TRUE(k.ok());
  ASSERT_EQ(k->size(), 3u);  // the ends are not reported
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ((*k)[i].frame, 1 + breaks[i + 1]);
    EXPECT_EQ((*k)[i].kind, KeyposeKind::key);
    EXPECT_DOUBLE_EQ((*k)[i].gv, a.gv[(*k)[i].frame]);
  }
  const auto with_ends = (*make_method("simplify:epsilon=0.001,ends=true"))->extract(a, {});
  ASSERT_EQ(with_ends->size(), 5u);
  EXPECT_EQ(with_ends->front().frame, 1u);
  EXPECT_EQ(with_ends->back().frame, 140u);
}

TEST(CurveSimplificationMethod, EpsilonIsAFractionOfThePoseSpread) {
  // Scaling the motion's amplitude scales the spread and every distance alike: same keys.
  std::mt19937 rng(8);
  std::vector<std::vector<double>> vertices;
  for (int v = 0; v < 6; ++v) vertices.push_back(random_pose(rng, 48, 5));
  const auto poses = test::piecewise_linear(vertices, {0, 10, 25, 31, 50, 64});
  std::vector<test::Pose> small, large;
  for (const auto& p : poses) {
    small.push_back(p);
    test::Pose q(p);
    for (double& c : q) c *= 2.54;
    large.push_back(q);
  }
  auto m = make_method("simplify:epsilon=0.3");
  const auto a = (*m)->extract(test::synthetic_analysis(small), {});
  const auto b = (*m)->extract(test::synthetic_analysis(large), {});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->size(), b->size());
  EXPECT_GT(a->size(), 0u);
  for (std::size_t i = 0; i < a->size(); ++i) EXPECT_EQ((*a)[i].frame, (*b)[i].frame);
}

TEST(CurveSimplificationMethod, RefusesBadParameters) {
  auto unknown = make_method("simplify:eps=0.1");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().hint.find("epsilon, chord, ends"), std::string::npos);
  EXPECT_FALSE(make_method("simplify:epsilon=-1").ok());
  EXPECT_FALSE(make_method("simplify:chord=curved").ok());
  EXPECT_FALSE(make_method("simplify:ends=maybe").ok());
  auto m = make_method("simplify:chord=time,epsilon=0.25");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ((*m)->settings()["chord"], "time");
  EXPECT_EQ((*m)->settings()["epsilon_fraction_of_pose_spread"], 0.25);
}

}  // namespace
}  // namespace keypose
