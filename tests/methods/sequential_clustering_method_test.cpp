#include "keypose/methods/sequential_clustering_method.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "methods/synthetic_motion.hpp"

namespace keypose {
namespace {

TEST(SequentialClusterKeys, StartsAClusterAtEveryJump) {
  // Poses that hold still but for noise below delta / 2, with jumps of 10 at frames 40, 80, 130.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  std::vector<std::vector<double>> poses;
  for (int f = 0; f < 170; ++f) {
    const double level = 10.0 * ((f >= 40) + (f >= 80) + (f >= 130));
    std::vector<double> p(48);
    for (double& c : p) c = level + noise(rng);  // every coordinate jumps: RMS jump 10 * sqrt(3)
    poses.push_back(p);
  }
  const PoseTrajectory t = test::raw_trajectory(poses);
  EXPECT_EQ(sequential_cluster_keys(t, 5.0), (std::vector<std::size_t>{0, 40, 80, 130}));
  EXPECT_EQ(sequential_cluster_keys(t, 100.0), (std::vector<std::size_t>{0}));
}

TEST(SequentialClusterKeys, OnADriftKeysComeEveryDeltaOverSpeed) {
  // Pose i is i * u with RMS |u| = 1, so poses i and j are |i - j| apart: with delta 2.5 a new
  // key comes 3 frames after the last one.
  std::vector<std::vector<double>> poses;
  for (int f = 0; f < 20; ++f) poses.push_back({double(f), 0, 0, 0, double(f), 0});  // 2 points: RMS |u| = 1
  const PoseTrajectory t = test::raw_trajectory(poses);
  EXPECT_EQ(sequential_cluster_keys(t, 2.5), (std::vector<std::size_t>{0, 3, 6, 9, 12, 15, 18}));
  // Strictly greater: a distance of exactly delta joins the cluster.
  EXPECT_EQ(sequential_cluster_keys(t, 3.0), (std::vector<std::size_t>{0, 4, 8, 12, 16}));
  EXPECT_TRUE(sequential_cluster_keys(test::raw_trajectory({}), 1.0).empty());
}

TEST(SequentialClusteringMethod, ReportsTheJumpsOfABodyInAnalysisFrames) {
  // A body whose arms take three set positions (changes at kept frames 30 and 75) while it
  // walks on; two skipped frames first.
  const test::Pose body = test::standing_body();
  std::vector<test::Pose> frames = {test::scaled(body, 2), test::scaled(body, 2)};
  for (int f = 0; f < 110; ++f) {
    test::Pose p(body);
    const double lift = f < 30 ? 0 : (f < 75 ? 20 : 40);
    for (int j : {6, 7, 8, 9}) p[3 * j + 1] += lift;  // wrists and fingers up
    frames.push_back(test::transformed(p, Mat3::identity(), {0, 0, 0.5 * f}));
  }
  const MotionAnalysis a = test::synthetic_analysis(frames, 1.0 / 120, 2);
  // The levels are 8.7 apart (RMS); the spread is 6.7, so delta = 0.5 spread = 3.3.
  auto m = make_method("cluster:delta=0.5");
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE((*m)->needs_body_points());
  const auto k = (*m)->extract(a, {});
  ASSERT_TRUE(k.ok());
  ASSERT_EQ(k->size(), 2u);
  EXPECT_EQ((*k)[0].frame, 32u);
  EXPECT_EQ((*k)[1].frame, 77u);
  EXPECT_EQ((*k)[0].kind, KeyposeKind::key);
  const auto with_first = (*make_method("cluster:delta=0.5,ends=true"))->extract(a, {});
  ASSERT_EQ(with_first->size(), 3u);
  EXPECT_EQ(with_first->front().frame, 2u);
}

TEST(SequentialClusteringMethod, RefusesBadParameters) {
  auto unknown = make_method("cluster:epsilon=1");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().hint.find("delta, ends"), std::string::npos);
  EXPECT_FALSE(make_method("cluster:delta=-0.5").ok());
  EXPECT_FALSE(make_method("cluster:delta=x").ok());
  EXPECT_EQ((*make_method("cluster:delta=0.75"))->settings()["delta_fraction_of_pose_spread"], 0.75);
}

}  // namespace
}  // namespace keypose
