#include "keypose/methods/salient_poses_method.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "keypose/methods/curve_simplification_method.hpp"
#include "methods/synthetic_motion.hpp"

namespace keypose {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

PoseTrajectory random_walk(std::mt19937& rng, std::size_t n, std::size_t points, double offset) {
  std::normal_distribution<double> step(0, 1);
  std::vector<std::vector<double>> poses;
  std::vector<double> p(3 * points, offset);
  for (std::size_t f = 0; f < n; ++f) {
    for (double& c : p) c += step(rng);
    poses.push_back(p);
  }
  return test::raw_trajectory(poses);
}

/// Every squared segment error, table[a][b], from the same computation the DP reads.
std::vector<std::vector<double>> error_table(const InterpolationErrors& e) {
  const std::size_t n = e.pose_count();
  std::vector<std::vector<double>> table(n, std::vector<double>(n, infinity));
  std::vector<double> column(n);
  for (std::size_t b = 1; b < n; ++b) {
    const std::size_t reach = std::min(b, e.max_segment());
    e.segment_errors_ending_at(b, std::span<double>(column).first(reach), infinity);
    for (std::size_t a = b - reach; a < b; ++a) table[a][b] = column[b - 1 - a];
  }
  return table;
}

/// The best squared objective over every choice of k interior keys.
double brute_force(const std::vector<std::vector<double>>& table, std::size_t k) {
  const std::size_t n = table.size();
  double best = infinity;
  std::vector<std::size_t> keys(k);
  // Enumerate k-subsets of 1..n-2 in lexicographic order.
  for (std::size_t i = 0; i < k; ++i) keys[i] = i + 1;
  for (;;) {
    double worst = 0;
    std::size_t previous = 0;
    for (std::size_t key : keys) {
      worst = std::max(worst, table[previous][key]);
      previous = key;
    }
    worst = std::max(worst, table[previous][n - 1]);
    best = std::min(best, worst);
    std::size_t i = k;
    while (i > 0 && keys[i - 1] == n - 2 - (k - i)) --i;
    if (i == 0) break;
    ++keys[i - 1];
    for (std::size_t j = i; j < k; ++j) keys[j] = keys[j - 1] + 1;
  }
  return best;
}

double objective_of(const std::vector<std::vector<double>>& table, const std::vector<std::size_t>& keys) {
  double worst = 0;
  std::size_t previous = 0;
  for (std::size_t key : keys) {
    worst = std::max(worst, table[previous][key]);
    previous = key;
  }
  return std::max(worst, table[previous][table.size() - 1]);
}

TEST(InterpolationErrors, GramExpansionMatchesTheDirectDistance) {
  std::mt19937 rng(1);
  // Poses far from the origin: the centring inside keeps the expansion accurate.
  const PoseTrajectory t = random_walk(rng, 40, 16, 1000);
  const InterpolationErrors e(t, 0);
  EXPECT_EQ(e.max_segment(), 39u);
  for (std::size_t a = 0; a < 40; a += 3) {
    for (std::size_t b = a + 1; b < 40; b += 4) {
      for (std::size_t i = a; i <= b; ++i) {
        const double direct = std::pow(chord_distance(t, a, b, i, ChordDistance::time), 2) * 16;
        EXPECT_NEAR(e.squared(a, b, i), direct, 1e-9 * (1 + direct)) << a << " " << b << " " << i;
      }
    }
  }
}

TEST(InterpolationErrors, SegmentErrorsAreTheLargestTermsExactly) {
  std::mt19937 rng(2);
  const PoseTrajectory t = random_walk(rng, 30, 3, 5);
  const InterpolationErrors e(t, 12);
  const auto table = error_table(e);
  for (std::size_t b = 1; b < 30; ++b) {
    for (std::size_t a = b - std::min<std::size_t>(b, 12); a < b; ++a) {
      double largest = 0;
      for (std::size_t i = a + 1; i < b; ++i) largest = std::max(largest, e.squared(a, b, i));
      EXPECT_EQ(table[a][b], largest) << a << " " << b;
    }
  }
  // A cap reports segments above it as infinite and leaves every other value unchanged.
  std::vector<double> capped(12);
  const double cap = table[10][20];
  e.segment_errors_ending_at(20, capped, cap);
  for (std::size_t a = 8; a < 20; ++a) {
    if (table[a][20] <= cap) {
      EXPECT_EQ(capped[19 - a], table[a][20]);
    } else {
      EXPECT_EQ(capped[19 - a], infinity);
    }
  }
}

TEST(SelectSalientPoses, EqualsBruteForceOnSmallTrajectories) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> length(2, 12);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = length(rng);
    const PoseTrajectory t = random_walk(rng, n, 1 + trial % 4, 0);
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, std::min<std::size_t>(4, n - 2))(rng);
    // Every third trial limits segments to a width that still allows a selection.
    std::size_t width = 0;
    if (trial % 3 == 0) {
      const std::size_t least = (n - 1 + k) / (k + 1);
      width = std::uniform_int_distribution<std::size_t>(least, n - 1)(rng);
    }
    const auto table = error_table(InterpolationErrors(t, width));
    for (bool prune : {true, false}) {
      SalientOptions options;
      options.max_segment = width;
      options.prune = prune;
      const Result<SalientSelection> s = select_salient_poses(t, k, options);
      ASSERT_TRUE(s.ok()) << s.error().to_string();
      ASSERT_EQ(s->keys.size(), k);
      EXPECT_TRUE(std::is_sorted(s->keys.begin(), s->keys.end()));
      if (k > 0) {
        EXPECT_GE(s->keys.front(), 1u);
        EXPECT_LE(s->keys.back(), n - 2);
      }
      EXPECT_EQ(s->squared_objective, brute_force(table, k)) << "trial " << trial << " n " << n << " k " << k;
      EXPECT_EQ(objective_of(table, s->keys), s->squared_objective);
      EXPECT_DOUBLE_EQ(s->max_error, std::sqrt(s->squared_objective / static_cast<double>(t.point_count)));
    }
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(SelectSalientPoses, PruningChangesNoKey) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    const PoseTrajectory t = random_walk(rng, 200, 16, 0);
    const std::size_t k = 1 + trial * 2;
    SalientOptions plain;
    plain.prune = false;
    const auto a = select_salient_poses(t, k);
    const auto b = select_salient_poses(t, k, plain);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->keys, b->keys);
    EXPECT_EQ(a->squared_objective, b->squared_objective);
  }
}

TEST(SelectSalientPoses, FindsTheBreakpointsOfAPiecewiseLinearTrajectory) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0, 10);
  const std::vector<std::size_t> breaks = {0, 17, 40, 41, 77, 100};
  std::vector<std::vector<double>> vertices(breaks.size(), std::vector<double>(48));
  for (auto& v : vertices)
    for (double& c : v) c = n(rng);
  const PoseTrajectory t = test::raw_trajectory(test::piecewise_linear(vertices, breaks));
  const auto s = select_salient_poses(t, 4);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->keys, (std::vector<std::size_t>{17, 40, 41, 77}));
  EXPECT_LT(s->max_error, 1e-5);
}

TEST(SelectSalientPoses, IsNeverWorseThanGreedySplitting) {
  // Curve simplification with the time chord is the greedy counterpart of the same objective.
  std::mt19937 rng(12);
  for (int trial = 0; trial < 8; ++trial) {
    const PoseTrajectory t = random_walk(rng, 150, 16, 0);
    const std::vector<std::size_t> greedy = simplify_pose_curve(t, 1.5 + 0.5 * trial, ChordDistance::time);
    ASSERT_GE(greedy.size(), 3u);
    double greedy_error = 0;
    for (std::size_t s = 0; s + 1 < greedy.size(); ++s)
      for (std::size_t i = greedy[s]; i <= greedy[s + 1]; ++i)
        greedy_error = std::max(greedy_error, chord_distance(t, greedy[s], greedy[s + 1], i, ChordDistance::time));
    const auto optimal = select_salient_poses(t, greedy.size() - 2);
    ASSERT_TRUE(optimal.ok());
    EXPECT_LE(optimal->max_error, greedy_error * (1 + 1e-9));
  }
}

TEST(SelectSalientPoses, RefusesImpossibleRequests) {
  std::mt19937 rng(3);
  const PoseTrajectory t = random_walk(rng, 10, 2, 0);
  EXPECT_TRUE(select_salient_poses(t, 8).ok());
  EXPECT_FALSE(select_salient_poses(t, 9).ok());  // only 8 interior frames
  SalientOptions narrow;
  narrow.max_segment = 2;
  EXPECT_FALSE(select_salient_poses(t, 3, narrow).ok());  // 4 segments of <= 2 frames cover only 8
  EXPECT_TRUE(select_salient_poses(t, 4, narrow).ok());
}

TEST(SalientPosesMethod, ReportsInteriorKeysAndOptionallyTheEnds) {
  // Arms moving piecewise-linearly with breakpoints at kept frames 25 and 60 of 90, one skipped frame.
  const test::Pose body = test::standing_body();
  std::mt19937 rng(6);
  std::normal_distribution<double> n(0, 6);
  std::vector<std::vector<double>> offsets(4, std::vector<double>(48));
  for (auto& o : offsets)
    for (double& c : o) c = n(rng);
  std::vector<test::Pose> frames = {test::scaled(body, 1.5)};
  for (const auto& o : test::piecewise_linear(offsets, {0, 25, 60, 89})) {
    test::Pose p(body);
    for (std::size_t c = 0; c < 48; ++c) p[c] += o[c];
    frames.push_back(p);
  }
  const MotionAnalysis a = test::synthetic_analysis(frames, 1.0 / 120, 1);
  auto m = make_method("salient");
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE((*m)->needs_body_points());
  MethodRequest request;
  request.keypose_count = 2;
  const auto k = (*m)->extract(a, request);
  ASSERT_TRUE(k.ok()) << k.error().to_string();
  ASSERT_EQ(k->size(), 2u);
  EXPECT_EQ((*k)[0].frame, 26u);
  EXPECT_EQ((*k)[1].frame, 61u);
  EXPECT_EQ((*k)[0].kind, KeyposeKind::key);
  EXPECT_TRUE(std::isnan((*k)[0].prominence));
  const auto ends = (*make_method("salient:count=2,ends=true"))->extract(a, {});
  ASSERT_TRUE(ends.ok());
  ASSERT_EQ(ends->size(), 4u);
  EXPECT_EQ(ends->front().frame, 1u);
  EXPECT_EQ(ends->back().frame, 90u);
  // A segment limit the answer obeys changes nothing; one it cannot obey is refused.
  const auto limited = (*make_method("salient:count=2,max_segment=0.4"))->extract(a, {});
  ASSERT_TRUE(limited.ok());
  EXPECT_EQ((*limited)[0].frame, 26u);
  EXPECT_FALSE((*make_method("salient:count=2,max_segment=0.2"))->extract(a, {}).ok());
}

TEST(SalientPosesMethod, RefusesBadParametersAndAMissingCount) {
  auto m = make_method("salient");
  const auto none = (*m)->extract(test::synthetic_analysis({test::standing_body(), test::standing_body()}), {});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().hint.find("count"), std::string::npos);
  auto unknown = make_method("salient:k=3");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().hint.find("count, max_segment, ends"), std::string::npos);
  EXPECT_FALSE(make_method("salient:count=0").ok());
  EXPECT_FALSE(make_method("salient:max_segment=-1").ok());
}

}  // namespace
}  // namespace keypose
