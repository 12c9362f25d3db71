#include "keypose/core/extrema.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

std::vector<std::size_t> indices(const std::vector<Extremum>& e, ExtremumKind kind) {
  std::vector<std::size_t> out;
  for (const Extremum& x : e)
    if (x.kind == kind) out.push_back(x.index);
  return out;
}

TEST(Extrema, StrictPeaksAndValleys) {
  const std::vector<double> s = {0, 2, 1, 3, 0, 1};
  const auto e = find_local_extrema(s, ExtremaSelection::both);
  EXPECT_EQ(indices(e, ExtremumKind::maximum), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(indices(e, ExtremumKind::minimum), (std::vector<std::size_t>{2, 4}));
}

TEST(Extrema, EndpointsAreNeverExtrema) {
  const std::vector<double> s = {5, 1, 2, 3, 9};
  const auto e = find_local_extrema(s, ExtremaSelection::both);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].index, 1u);
  EXPECT_EQ(e[0].kind, ExtremumKind::minimum);
}

TEST(Extrema, PlateauIsOneExtremumAtItsMiddle) {
  EXPECT_EQ(
      indices(find_local_extrema(std::vector<double>{0, 4, 4, 4, 0}, ExtremaSelection::maxima), ExtremumKind::maximum),
      (std::vector<std::size_t>{2}));
  // Even length: the lower middle.
  EXPECT_EQ(indices(find_local_extrema(std::vector<double>{9, 1, 1, 1, 1, 9}, ExtremaSelection::minima),
                    ExtremumKind::minimum),
            (std::vector<std::size_t>{2}));
}

TEST(Extrema, StepIsNoExtremum) {
  EXPECT_TRUE(find_local_extrema(std::vector<double>{0, 1, 1, 2}, ExtremaSelection::both).empty());
}

TEST(Extrema, PlateauTouchingAnEndIsNotReported) {
  EXPECT_TRUE(find_local_extrema(std::vector<double>{3, 3, 1, 0}, ExtremaSelection::both).empty());
}

TEST(Extrema, ShortSignalsHaveNone) {
  EXPECT_TRUE(find_local_extrema(std::vector<double>{}, ExtremaSelection::both).empty());
  EXPECT_TRUE(find_local_extrema(std::vector<double>{1}, ExtremaSelection::both).empty());
  EXPECT_TRUE(find_local_extrema(std::vector<double>{1, 2}, ExtremaSelection::both).empty());
}

TEST(Extrema, SelectionFilters) {
  const std::vector<double> s = {0, 2, 1, 3, 0};  // maxima at 1 and 3, a minimum at 2
  EXPECT_EQ(find_local_extrema(s, ExtremaSelection::maxima).size(), 2u);
  EXPECT_EQ(find_local_extrema(s, ExtremaSelection::minima).size(), 1u);
  EXPECT_EQ(find_local_extrema(s, ExtremaSelection::both).size(), 3u);
}

/// Brute force from the definition: a maximal run of equal samples with both outer
/// neighbours lower (or both higher), not touching an end; reported at its lower middle.
std::vector<Extremum> brute_force(const std::vector<double>& s) {
  std::vector<Extremum> out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    std::size_t a = i, b = i;
    while (a > 0 && s[a - 1] == s[i]) --a;
    while (b + 1 < s.size() && s[b + 1] == s[i]) ++b;
    if (a == 0 || b + 1 == s.size() || i != a + (b - a) / 2) continue;
    if (s[a - 1] < s[i] && s[b + 1] < s[i]) out.push_back({i, ExtremumKind::maximum});
    if (s[a - 1] > s[i] && s[b + 1] > s[i]) out.push_back({i, ExtremumKind::minimum});
  }
  return out;
}

TEST(Extrema, MatchesBruteForceOnRandomSignalsWithTies) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> level(0, 4);  // few levels: many plateaus
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> s(static_cast<std::size_t>(1 + trial % 40));
    for (double& v : s) v = level(rng);
    const auto fast = find_local_extrema(s, ExtremaSelection::both);
    const auto slow = brute_force(s);
    ASSERT_EQ(fast.size(), slow.size()) << "trial " << trial;
    for (std::size_t k = 0; k < fast.size(); ++k) {
      EXPECT_EQ(fast[k].index, slow[k].index);
      EXPECT_EQ(fast[k].kind, slow[k].kind);
    }
  }
}

TEST(Prominence, ByHand) {
  //                          0  1  2  3  4  5  6
  const std::vector<double> s = {0, 5, 2, 4, 1, 6, 0};
  // Peak 3 (4): left stops at 5 (higher) with min 2, right stops at 6 with min 1: 4 - 2 = 2.
  EXPECT_DOUBLE_EQ(prominence(s, {3, ExtremumKind::maximum}), 2.0);
  // Peak 1 (5): left min 0 (end), right stops at 6 with min 1: 5 - 1 = 4.
  EXPECT_DOUBLE_EQ(prominence(s, {1, ExtremumKind::maximum}), 4.0);
  // Highest peak 5 (6): no higher point, mins 0 and 0: 6.
  EXPECT_DOUBLE_EQ(prominence(s, {5, ExtremumKind::maximum}), 6.0);
  // Valley 4 (1): mirror: left stops at 0 (lower) with max 5... -> 1 vs nearest lower: 4 - ...
  // negated: heights 0,-5,-2,-4,-1,-6,0; peak -1 at 4: left stops at 0 (index 0, -0 > -1) with
  // min -5; right stops at index 6 (0 > -1) with min -6: -1 - max(-5,-6) = 4.
  EXPECT_DOUBLE_EQ(prominence(s, {4, ExtremumKind::minimum}), 4.0);
}

}  // namespace
}  // namespace keypose

namespace keypose {
namespace {

TEST(Prominences, OnePassGivesWhatTheScanPerExtremumGives) {
  // Random walks, few distinct levels (ties and plateaus), long rises, both kinds; bit for bit.
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 2 + random() % 3000;
    const int levels = trial % 4 == 0 ? 4 : 1000;
    std::vector<double> signal(n);
    double walk = 0;
    for (std::size_t i = 0; i < n; ++i) {
      walk += static_cast<double>(static_cast<int>(random() % 7) - 3) +
              (trial % 3 == 0 ? 0.01 * static_cast<double>(i % 50) : 0.0);
      signal[i] = trial % 2 == 0 ? walk : static_cast<double>(random() % levels) / 7.0;
    }
    std::vector<Extremum> extrema = find_local_extrema(signal, ExtremaSelection::both);
    // Any order of the extrema (some repeated), not only find_local_extrema's.
    if (trial % 5 == 0 && !extrema.empty()) {
      extrema.push_back(extrema.front());
      std::shuffle(extrema.begin(), extrema.end(), random);
    }
    const std::vector<double> fast = prominences(signal, extrema);
    ASSERT_EQ(fast.size(), extrema.size());
    for (std::size_t k = 0; k < extrema.size(); ++k) {
      const double slow = prominence(signal, extrema[k]);
      ASSERT_EQ(std::memcmp(&slow, &fast[k], sizeof slow), 0) << "trial " << trial << " extremum " << k;
    }
  }
  // With a NaN in the signal it still gives the scan's answers.
  std::vector<double> with_nan = {0, 3, 1, 2, 0, std::nan(""), 5, 1, 4, 0, 2, 1, 3, 0, 1, 0, 2, 0};
  const std::vector<Extremum> extrema = find_local_extrema(with_nan, ExtremaSelection::both);
  const std::vector<double> fast = prominences(with_nan, extrema);
  for (std::size_t k = 0; k < extrema.size(); ++k) {
    const double slow = prominence(with_nan, extrema[k]);
    EXPECT_EQ(std::memcmp(&slow, &fast[k], sizeof slow), 0) << k;
  }
}

}  // namespace
}  // namespace keypose
