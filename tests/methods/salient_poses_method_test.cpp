#include "keypose/methods/salient_poses_method.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "keypose/methods/curve_simplification_method.hpp"
#include "keypose/readers/motion_file.hpp"
#include "methods/synthetic_motion.hpp"
#include "test_support.hpp"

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

/// Random vertices joined by straight lines in time, with corners at frames 17, 40, 41 and 77
/// of 0..100: the 4 keys at the corners interpolate it without error.
PoseTrajectory corners_at_17_40_41_77() {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0, 10);
  const std::vector<std::size_t> breaks = {0, 17, 40, 41, 77, 100};
  std::vector<std::vector<double>> vertices(breaks.size(), std::vector<double>(48));
  for (auto& v : vertices)
    for (double& c : v) c = n(rng);
  return test::raw_trajectory(test::piecewise_linear(vertices, breaks));
}

TEST(SelectSalientPoses, FindsTheBreakpointsOfAPiecewiseLinearTrajectory) {
  const PoseTrajectory t = corners_at_17_40_41_77();
  const auto s = select_salient_poses(t, 4);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->keys, (std::vector<std::size_t>{17, 40, 41, 77}));
  EXPECT_LT(s->max_error, 1e-5);
}

TEST(FewestSalientPoses, TakesAsManyKeysAsTheErrorBoundNeeds) {
  const PoseTrajectory t = corners_at_17_40_41_77();
  // Four corners: no three keys come near, four are exact.
  const auto three = select_salient_poses(t, 3);
  ASSERT_TRUE(three.ok());
  const auto tight = fewest_salient_poses(t, 1e-3);
  ASSERT_TRUE(tight.ok());
  EXPECT_EQ(tight->keys, (std::vector<std::size_t>{17, 40, 41, 77}));
  // A bound the three-key optimum just meets gives three keys; anything looser, fewer or equal.
  const auto at_three = fewest_salient_poses(t, three->max_error);
  ASSERT_TRUE(at_three.ok());
  EXPECT_LE(at_three->keys.size(), 3u);
  EXPECT_LE(at_three->max_error, three->max_error);
  const auto loose = fewest_salient_poses(t, 1e9);
  ASSERT_TRUE(loose.ok());
  EXPECT_EQ(loose->keys.size(), 1u);
  // A segment limit raises the fewest keys to what it needs.
  SalientOptions narrow;
  narrow.max_segment = 30;
  const auto limited = fewest_salient_poses(t, 1e9, narrow);
  ASSERT_TRUE(limited.ok());
  EXPECT_EQ(limited->keys.size(), 3u);  // 4 segments of <= 30 frames cover 100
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
  EXPECT_EQ((*m)->label(), "Salient poses (count-informed)");
  // With an error bound the count is the method's own: the two corners, whatever was requested.
  auto bounded = make_method("salient:error=0.001");
  ASSERT_TRUE(bounded.ok());
  EXPECT_EQ((*bounded)->label(), "Salient poses (error 0.001)");
  EXPECT_EQ((*bounded)->settings()["count_source"], "error bound");
  MethodRequest five;
  five.keypose_count = 5;
  const auto own = (*bounded)->extract(a, five);
  ASSERT_TRUE(own.ok());
  ASSERT_EQ(own->size(), 2u);
  EXPECT_EQ((*own)[0].frame, 26u);
  EXPECT_EQ((*own)[1].frame, 61u);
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
  EXPECT_NE(unknown.error().hint.find("count, error, max_segment, ends"), std::string::npos);
  EXPECT_FALSE(make_method("salient:count=0").ok());
  EXPECT_FALSE(make_method("salient:max_segment=-1").ok());
  EXPECT_FALSE(make_method("salient:error=0").ok());
  EXPECT_FALSE(make_method("salient:error=x").ok());
  auto both = make_method("salient:count=2,error=0.5");
  ASSERT_FALSE(both.ok());
  EXPECT_EQ(both.error().kind, ErrorKind::bad_usage);
}

// ---- The approximation (exact=never, and automatic above the memory budget) ----

/// Frames [first, first + count) of a bundled CMU take as a trajectory (real motion).
PoseTrajectory cmu_trajectory(const std::string& name, std::size_t first, std::size_t count) {
  Warnings warnings;
  auto source = open_motion((test::cmu_dir() / name).string(), {}, warnings);
  EXPECT_TRUE(source.ok()) << name;
  AnalysisOptions options;
  options.keep.body_points = true;
  auto analysis = analyze_motion(**source, options);
  EXPECT_TRUE(analysis.ok()) << name;
  Result<PoseTrajectory> whole = pose_trajectory(*analysis, "test");
  EXPECT_TRUE(whole.ok()) << name;
  PoseTrajectory t;
  t.point_count = whole->point_count;
  t.pose_count = std::min(count, whole->pose_count - first);
  const std::size_t d = whole->dimension();
  t.coordinates.assign(whole->coordinates.begin() + static_cast<std::ptrdiff_t>(first * d),
                       whole->coordinates.begin() + static_cast<std::ptrdiff_t>((first + t.pose_count) * d));
  return t;
}

/// The largest RMS point distance of any pose from its segment's chord, computed directly.
double direct_objective(const PoseTrajectory& t, const std::vector<std::size_t>& keys) {
  std::vector<std::size_t> all = {0};
  all.insert(all.end(), keys.begin(), keys.end());
  all.push_back(t.pose_count - 1);
  double worst = 0;
  for (std::size_t s = 0; s + 1 < all.size(); ++s)
    for (std::size_t i = all[s] + 1; i < all[s + 1]; ++i)
      worst = std::max(worst, chord_distance(t, all[s], all[s + 1], i, ChordDistance::time));
  return worst;
}

bool valid_keys(const std::vector<std::size_t>& keys, std::size_t n) {
  for (std::size_t m = 0; m < keys.size(); ++m) {
    if (keys[m] < 1 || keys[m] > n - 2) return false;
    if (m > 0 && keys[m] <= keys[m - 1]) return false;
  }
  return true;
}

SalientOptions with(SalientExactness exactness) {
  SalientOptions o;
  o.exactness = exactness;
  return o;
}

struct Take {
  std::string file;
  std::size_t first, count;
};
const std::vector<Take>& real_takes() {
  static const std::vector<Take> takes = {
      {"124_01.amc", 100, 400}, {"124_02.amc", 300, 500}, {"07_01.amc", 0, 300}, {"93_04.amc", 0, 400}};
  return takes;
}

// Measured on these takes and k: U / OPT at most 1.15 (1.000 in 6 of 16), U / LB
// at most 2.19 (2.00 in most: the certificate's factor 2). A bound of 1.5 on U / OPT leaves a
// margin and still fails a selection that is merely feasible, such as even spacing.
constexpr double approximation_factor = 1.5;

TEST(ApproximateSalientPoses, BracketsTheOptimumOnRealTakes) {
  double worst_ratio = 0, worst_gap = 0, even_ratio = 0;
  for (const Take& take : real_takes()) {
    const PoseTrajectory t = cmu_trajectory(take.file, take.first, take.count);
    for (std::size_t k : {2, 5, 10, 20}) {
      const auto exact = select_salient_poses(t, k, with(SalientExactness::always));
      const auto approx = select_salient_poses(t, k, with(SalientExactness::never));
      ASSERT_TRUE(exact.ok() && approx.ok());
      EXPECT_TRUE(exact->exact);
      EXPECT_FALSE(approx->exact);
      ASSERT_EQ(approx->keys.size(), k);
      EXPECT_TRUE(valid_keys(approx->keys, t.pose_count));
      const double opt = exact->max_error;
      // The reported error is the selection's own, and the bound holds.
      EXPECT_NEAR(approx->max_error, direct_objective(t, approx->keys), 1e-9 * opt);
      EXPECT_LE(approx->lower_bound, opt * (1 + 1e-9)) << take.file << " k " << k;
      EXPECT_GE(approx->max_error, opt * (1 - 1e-9)) << take.file << " k " << k;
      EXPECT_LE(approx->max_error, approximation_factor * opt) << take.file << " k " << k;
      EXPECT_GT(approx->lower_bound, 0);
      worst_ratio = std::max(worst_ratio, approx->max_error / opt);
      std::vector<std::size_t> even;
      for (std::size_t m = 1; m <= k; ++m) even.push_back(m * (t.pose_count - 1) / (k + 1));
      even_ratio = std::max(even_ratio, direct_objective(t, even) / opt);
      worst_gap = std::max(worst_gap, approx->max_error / approx->lower_bound);
    }
  }
  std::printf("real takes: U/OPT at most %.3f, U/LB at most %.3f; even spacing at most %.3f x OPT\n", worst_ratio,
              worst_gap, even_ratio);
  EXPECT_GT(even_ratio, approximation_factor);  // the factor tells a good selection from a feasible one
  // Nothing proves the certificate within a factor of the optimum; measured, it stays near 2.
  EXPECT_LE(worst_gap, 3.0);
}

TEST(ApproximateSalientPoses, BracketsTheOptimumOnRandomWalks) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 12; ++trial) {
    const PoseTrajectory t = random_walk(rng, 60 + 20 * trial, 1 + trial % 16, 0);
    for (std::size_t k : {1, 3, 9}) {
      const auto exact = select_salient_poses(t, k, with(SalientExactness::always));
      const auto approx = select_salient_poses(t, k, with(SalientExactness::never));
      ASSERT_TRUE(exact.ok() && approx.ok());
      ASSERT_EQ(approx->keys.size(), k);
      EXPECT_TRUE(valid_keys(approx->keys, t.pose_count));
      EXPECT_LE(approx->lower_bound, exact->max_error * (1 + 1e-9)) << trial << " " << k;
      EXPECT_GE(approx->max_error, exact->max_error * (1 - 1e-9)) << trial << " " << k;
      EXPECT_LE(approx->max_error, 2 * exact->max_error) << trial << " " << k;
    }
  }
}

TEST(ApproximateSalientPoses, FindsTheBreakpointsOfAPiecewiseLinearTrajectory) {
  const PoseTrajectory t = corners_at_17_40_41_77();
  const auto s = select_salient_poses(t, 4, with(SalientExactness::never));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->keys, (std::vector<std::size_t>{17, 40, 41, 77}));
  EXPECT_LT(s->max_error, 1e-5);
  // Fewer keys cannot: the certificate proves it (windows around the corners, those at 40 and
  // 41 included, as window interiors are disjoint).
  for (std::size_t k : {1, 2, 3}) {
    const auto fewer = select_salient_poses(t, k, with(SalientExactness::never));
    ASSERT_TRUE(fewer.ok());
    EXPECT_GT(fewer->lower_bound, 0.1) << k;
    EXPECT_LE(fewer->lower_bound, select_salient_poses(t, k)->max_error * (1 + 1e-9)) << k;
  }
}

TEST(ApproximateSalientPoses, MotionWithoutErrorNeedsNothingSpecial) {
  // Still poses, then a constant velocity: a selection without error exists, and nothing
  // divides by zero or loops on a zero threshold.
  std::vector<std::vector<double>> poses(50, std::vector<double>(48, 2.0));
  for (std::size_t f = 0; f < 50; ++f) poses.push_back(std::vector<double>(48, 2.0 + 0.5 * static_cast<double>(f)));
  const PoseTrajectory t = test::raw_trajectory(poses);
  for (std::size_t k : {1, 3, 20}) {
    const auto s = select_salient_poses(t, k, with(SalientExactness::never));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->keys.size(), k);
    EXPECT_TRUE(valid_keys(s->keys, t.pose_count));
    EXPECT_LT(s->max_error, 1e-9) << k;
  }
  const auto fewest = fewest_salient_poses(t, 1e-6, with(SalientExactness::never));
  ASSERT_TRUE(fewest.ok());
  EXPECT_EQ(fewest->keys.size(), 1u);  // the corner
  EXPECT_LT(direct_objective(t, fewest->keys), 1e-6);
}

/// The fewest keys as the method defined them before the window bound: k = 1, 2, ... in turn.
Result<SalientSelection> fewest_by_trying_every_count(const PoseTrajectory& t, double bound) {
  Result<SalientSelection> last = select_salient_poses(t, 1, with(SalientExactness::always));
  for (std::size_t k = 2; last && last->max_error > bound && k + 1 < t.pose_count; ++k)
    last = select_salient_poses(t, k, with(SalientExactness::always));
  return last;
}

TEST(FewestSalientPoses, StartingAtTheWindowBoundChangesNothingAndTheCoverMeetsTheBound) {
  int checked = 0;
  for (const Take& take : real_takes()) {
    const PoseTrajectory t = cmu_trajectory(take.file, take.first, take.count / 2);
    const double spread = pose_spread(t);
    for (double fraction : {0.02, 0.05, 0.1, 0.3}) {
      const double bound = fraction * spread;
      const auto reference = fewest_by_trying_every_count(t, bound);
      const auto exact = fewest_salient_poses(t, bound, with(SalientExactness::always));
      const auto approx = fewest_salient_poses(t, bound, with(SalientExactness::never));
      ASSERT_TRUE(reference.ok() && exact.ok() && approx.ok());
      EXPECT_EQ(exact->keys, reference->keys) << take.file << " " << fraction;
      EXPECT_EQ(exact->squared_objective, reference->squared_objective);
      // The window bound is a true lower bound on the fewest keys (when the bound is met).
      if (reference->max_error <= bound) {
        EXPECT_LE(exact->fewest_possible, reference->keys.size()) << take.file << " " << fraction;
        EXPECT_LE(approx->fewest_possible, reference->keys.size()) << take.file << " " << fraction;
      }
      // The greedy cover: every segment within the bound, checked directly, and no fewer keys
      // than any selection within it needs.
      EXPECT_FALSE(approx->exact);
      EXPECT_TRUE(valid_keys(approx->keys, t.pose_count));
      EXPECT_LE(direct_objective(t, approx->keys), bound * (1 + 1e-12)) << take.file << " " << fraction;
      EXPECT_GE(approx->keys.size(), approx->fewest_possible);
      EXPECT_GE(approx->keys.size(), 1u);
      // Measured: the cover needs the exact fewest keys or one more.
      if (reference->max_error <= bound) {
        EXPECT_LE(approx->keys.size(), reference->keys.size() + 1) << take.file << " " << fraction;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 16);
}

/// A long take from real frames: a bundled take played forwards and backwards in turn.
MotionAnalysis long_real_analysis(std::size_t frames) {
  const PoseTrajectory real = cmu_trajectory("124_02.amc", 0, 100000);
  const std::size_t period = 2 * (real.pose_count - 1);
  std::vector<test::Pose> poses;
  poses.reserve(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t phase = f % period;
    const std::size_t i = phase < real.pose_count ? phase : period - phase;
    const auto p = real.pose(i);
    poses.emplace_back(p.begin(), p.end());
  }
  return test::synthetic_analysis(poses, 1.0 / 120);
}

TEST(SalientPosesMethod, ALongTakeIsApproximatedAndSaysSo) {
  const MotionAnalysis a = long_real_analysis(20000);
  auto m = make_method("salient:count=150");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ((*m)->settings()["exact"], "auto");
  Warnings notes;
  MethodRequest request;
  request.notes = &notes;
  const auto k = (*m)->extract(a, request);
  ASSERT_TRUE(k.ok()) << k.error().to_string();
  EXPECT_EQ(k->size(), 150u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].message.find("20000 frames and 150 keys need"), std::string::npos) << notes[0].message;
  EXPECT_NE(notes[0].message.find("of the optimum"), std::string::npos) << notes[0].message;
  // Without a listener it still works; exact=always refuses as before.
  EXPECT_TRUE((*m)->extract(a, {}).ok());
  const auto refused = (*make_method("salient:count=150,exact=always"))->extract(a, {});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("MB, more than 240 MB"), std::string::npos);
  // The error mode too.
  Warnings error_notes;
  request.notes = &error_notes;
  const auto bounded = (*make_method("salient:error=0.1"))->extract(a, request);
  ASSERT_TRUE(bounded.ok());
  EXPECT_GE(bounded->size(), 1u);
  ASSERT_EQ(error_notes.size(), 1u);
  EXPECT_NE(error_notes[0].message.find("no fewer than"), std::string::npos) << error_notes[0].message;
}

TEST(SalientPosesMethod, ShortTakesStayExactAndSayNothing) {
  const MotionAnalysis a = long_real_analysis(1500);
  Warnings notes;
  MethodRequest request;
  request.notes = &notes;
  const auto automatic = (*make_method("salient:count=12"))->extract(a, request);
  const auto always = (*make_method("salient:count=12,exact=always"))->extract(a, {});
  ASSERT_TRUE(automatic.ok() && always.ok());
  EXPECT_TRUE(notes.empty());
  ASSERT_EQ(automatic->size(), always->size());
  for (std::size_t i = 0; i < automatic->size(); ++i) EXPECT_EQ((*automatic)[i].frame, (*always)[i].frame);
  const auto never = (*make_method("salient:count=12,exact=never"))->extract(a, request);
  ASSERT_TRUE(never.ok());
  EXPECT_EQ(never->size(), 12u);
  EXPECT_EQ(notes.size(), 1u);
}

}  // namespace
}  // namespace keypose
