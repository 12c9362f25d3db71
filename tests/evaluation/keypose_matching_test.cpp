#include "keypose/evaluation/keypose_matching.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "keypose/evaluation/match_tolerance.hpp"

namespace keypose {
namespace {

std::vector<double> uniform(std::size_t n, double tol) { return std::vector<double>(n, tol); }

TEST(KeyposeMatching, EachTruthIsMatchedAtMostOnce) {
  // Three keyposes crowd one truth: one match, not three.
  const std::vector<double> truth = {100};
  const std::vector<double> extracted = {98, 100, 103};
  const auto pairs = match_keyposes(extracted, truth, uniform(1, 10));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].extracted, 1u);  // the closest
  EXPECT_EQ(pairs[0].difference, 0.0);
}

TEST(KeyposeMatching, ToleranceIsStrict) {
  const std::vector<double> truth = {100};
  EXPECT_TRUE(match_keyposes(std::vector<double>{110}, truth, uniform(1, 10)).empty());
  EXPECT_EQ(match_keyposes(std::vector<double>{109.5}, truth, uniform(1, 10)).size(), 1u);
  EXPECT_EQ(match_keyposes(std::vector<double>{90.5}, truth, uniform(1, 10)).size(), 1u);
}

TEST(KeyposeMatching, EquidistantKeyposeGoesToTheEarlierTruth) {
  // 5 is 5 frames from both truths (tolerance 6): one pair, with truth 0.
  const std::vector<double> truth = {0, 10};
  const auto pairs = match_keyposes(std::vector<double>{5}, truth, uniform(2, 6));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].truth, 0u);
}

TEST(KeyposeMatching, TieDoesNotCostAMatch) {
  // A nearest-first greedy could give 5 to truth 10 and leave 11 unmatched; the optimum pairs both.
  const std::vector<double> truth = {0, 10};
  const auto pairs = match_keyposes(std::vector<double>{5, 11}, truth, uniform(2, 6));
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].truth, 0u);
  EXPECT_EQ(pairs[1].truth, 1u);
  const auto other = match_keyposes(std::vector<double>{-1, 5}, truth, uniform(2, 6));
  ASSERT_EQ(other.size(), 2u);
  EXPECT_EQ(other[0].truth, 0u);
  EXPECT_EQ(other[1].truth, 1u);
  EXPECT_EQ(other[1].difference, -5.0);
}

TEST(KeyposeMatching, NearestFirstGreedyIsNotOptimalButThisIs) {
  // Truths 0 and 10, tolerance 8; keyposes 6 and 13. Nearest-first pairs 6 with 10 (4 < 6),
  // leaving 13 with nothing (13 - 0 >= 8): one match. The optimum pairs 6 with 0 and 13 with 10.
  const std::vector<double> truth = {0, 10};
  const auto pairs = match_keyposes(std::vector<double>{6, 13}, truth, uniform(2, 8));
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].truth, 0u);
  EXPECT_EQ(pairs[1].truth, 1u);
}

TEST(KeyposeMatching, EmptyInputs) {
  const std::vector<double> truth = {0, 10};
  EXPECT_TRUE(match_keyposes({}, truth, uniform(2, 5)).empty());
  EXPECT_TRUE(match_keyposes(std::vector<double>{1, 2}, {}, {}).empty());
}

// Brute force: every one-to-one assignment of truths to keyposes (or to nothing).
struct Best {
  std::size_t pairs = 0;
  double distance = 0;
};

void brute(const std::vector<double>& e, const std::vector<double>& t, const std::vector<double>& tol, std::size_t j,
           std::vector<bool>& used, std::size_t pairs, double distance, Best& best) {
  if (j == t.size()) {
    if (pairs > best.pairs || (pairs == best.pairs && distance < best.distance - 1e-9)) best = {pairs, distance};
    return;
  }
  brute(e, t, tol, j + 1, used, pairs, distance, best);
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (used[i] || !(std::abs(e[i] - t[j]) < tol[j])) continue;
    used[i] = true;
    brute(e, t, tol, j + 1, used, pairs + 1, distance + std::abs(e[i] - t[j]), best);
    used[i] = false;
  }
}

TEST(KeyposeMatching, AgreesWithBruteForceOnRandomCases) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> count(0, 7);
  std::uniform_int_distribution<int> frame(0, 60);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<double> t, e;
    for (int k = count(rng); k > 0; --k) t.push_back(frame(rng));
    for (int k = count(rng); k > 0; --k) e.push_back(frame(rng));
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    std::sort(e.begin(), e.end());
    ToleranceOptions o;
    o.rule = trial % 2 == 0 ? IntervalRule::mean : IntervalRule::local;
    o.single_keypose_interval_frames = 30;
    const std::vector<double> tol = match_tolerances(t, o);
    const auto pairs = match_keyposes(e, t, tol);

    std::vector<bool> used(e.size(), false);
    Best best;
    brute(e, t, tol, 0, used, 0, 0, best);
    double distance = 0;
    std::vector<bool> e_used(e.size(), false), t_used(t.size(), false);
    for (const MatchedPair& p : pairs) {
      ASSERT_LT(std::abs(e[p.extracted] - t[p.truth]), tol[p.truth]);
      ASSERT_FALSE(e_used[p.extracted]);
      ASSERT_FALSE(t_used[p.truth]);
      e_used[p.extracted] = t_used[p.truth] = true;
      distance += std::abs(p.difference);
    }
    ASSERT_EQ(pairs.size(), best.pairs) << "trial " << trial;
    ASSERT_NEAR(distance, best.distance, 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace keypose
