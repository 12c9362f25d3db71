#include "keypose/methods/chord_search.hpp"

#include <random>

#include <gtest/gtest.h>

#include "keypose/core/motion_analysis.hpp"
#include "keypose/readers/motion_file.hpp"
#include "methods/synthetic_motion.hpp"
#include "test_support.hpp"

namespace keypose {
namespace {

/// The reference: every pose of (a, b) measured, the earliest of the farthest kept.
ChordFarthest scan(const PoseTrajectory& t, std::size_t a, std::size_t b, ChordDistance distance) {
  ChordFarthest out{a, -1};
  for (std::size_t i = a + 1; i < b; ++i) {
    const double d = chord_distance(t, a, b, i, distance);
    if (d > out.distance) out = {i, d};
  }
  return out;
}

void expect_as_the_scan(const PoseTrajectory& t, std::size_t a, std::size_t b, const ChordSearch& search) {
  for (ChordDistance d : {ChordDistance::time, ChordDistance::segment}) {
    const ChordFarthest want = scan(t, a, b, d), got = search.farthest(a, b, d);
    EXPECT_EQ(got.index, want.index) << a << ".." << b << " " << to_string(d);
    EXPECT_EQ(got.distance, want.distance) << a << ".." << b << " " << to_string(d);  // bit for bit
  }
}

TEST(ChordSearch, FindsWhatAScanOfEveryPoseFinds) {
  std::mt19937 rng(5);
  for (std::size_t n : {1, 2, 3, 17, 33, 100, 1000, 5000}) {
    // A random walk (a smooth curve, as poses are) with a few jumps (a far pose anywhere).
    std::vector<std::vector<double>> poses;
    std::normal_distribution<double> step(0, 1), jump(0, 50);
    std::vector<double> p(48, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (double& c : p) c += i % 397 == 200 ? jump(rng) : step(rng);
      poses.push_back(p);
    }
    const PoseTrajectory t = test::raw_trajectory(poses);
    const ChordSearch search(t);
    std::uniform_int_distribution<std::size_t> any(0, n - 1);
    for (int k = 0; k < 200; ++k) {
      std::size_t a = any(rng), b = any(rng);
      if (a > b) std::swap(a, b);
      expect_as_the_scan(t, a, b, search);
    }
    expect_as_the_scan(t, 0, n - 1, search);
  }
}

TEST(ChordSearch, AmongEquallyFarPosesTheEarliest) {
  // A pose repeated exactly: every cycle's pose at the same phase is as far as the others.
  std::vector<std::vector<double>> poses;
  for (std::size_t i = 0; i < 640; ++i) poses.push_back({double(i % 40 < 20 ? i % 40 : 40 - i % 40), 0, 0});
  const PoseTrajectory periodic = test::raw_trajectory(poses);
  const ChordSearch search(periodic);
  expect_as_the_scan(periodic, 0, 639, search);
  expect_as_the_scan(periodic, 0, 600, search);
  expect_as_the_scan(periodic, 7, 533, search);
  EXPECT_EQ(search.farthest(0, 600, ChordDistance::time).index, 20u);
  // Two equal spikes, the later one in the poses after the last whole block (read before the
  // blocks): the earlier still wins.
  std::vector<std::vector<double>> spikes(431, {0, 0, 0});
  spikes[20] = spikes[425] = {0, 5, 0};
  const PoseTrajectory two = test::raw_trajectory(spikes);
  const ChordSearch on_two(two);
  expect_as_the_scan(two, 0, 430, on_two);
  EXPECT_EQ(on_two.farthest(0, 430, ChordDistance::time).index, 20u);
  // Every pose the same: every distance 0, the first pose after a.
  const PoseTrajectory still = test::raw_trajectory(std::vector<std::vector<double>>(300, {1, 2, 3}));
  const ChordSearch on_still(still);
  EXPECT_EQ(on_still.farthest(10, 290, ChordDistance::time).index, 11u);
  EXPECT_EQ(on_still.farthest(10, 290, ChordDistance::time).distance, 0.0);
  EXPECT_EQ(on_still.farthest(10, 11, ChordDistance::time).distance, -1.0);
}

TEST(ChordSearch, OnARealTake) {
  Warnings warnings;
  auto source = open_motion((test::cmu_dir() / "93_05.amc").string(), {}, warnings);
  ASSERT_TRUE(source.ok()) << source.error().to_string();
  AnalysisOptions options;
  options.keep.body_points = true;
  Result<MotionAnalysis> a = analyze_motion(**source, options);
  ASSERT_TRUE(a.ok()) << a.error().to_string();
  Result<PoseTrajectory> t = pose_trajectory(*a, "test");
  ASSERT_TRUE(t.ok());
  const ChordSearch search(*t);
  std::mt19937 rng(9);
  std::uniform_int_distribution<std::size_t> any(0, t->pose_count - 1);
  for (int k = 0; k < 300; ++k) {
    std::size_t x = any(rng), y = any(rng);
    if (x > y) std::swap(x, y);
    expect_as_the_scan(*t, x, y, search);
  }
}

}  // namespace
}  // namespace keypose
