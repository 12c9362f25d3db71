#include "keypose/core/gv_keyposes.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

/// A GV curve with peaks every `period` frames, plus small jitter.
std::vector<double> periodic_gv(std::size_t frames, double period, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, jitter);
  std::vector<double> gv(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    gv[f] = std::exp(1.0 + 0.5 * std::cos(2 * M_PI * static_cast<double>(f) / period) + n(rng));
  }
  return gv;
}

TEST(GvKeyposes, LiteralTakesEveryRawExtremum) {
  const std::vector<double> gv = {1, 3, 2, 5, 4, 4, 6, 1};
  const auto k = extract_gv_keyposes(gv, 0, 0.1, GvKeyposeSettings::literal(ExtremaSelection::maxima));
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[0].frame, 1u);
  EXPECT_EQ(k[1].frame, 3u);
  EXPECT_EQ(k[2].frame, 6u);
  EXPECT_DOUBLE_EQ(k[2].gv, 6);
  EXPECT_NEAR(k[2].time, 0.6, 1e-12);
}

TEST(GvKeyposes, SkippedFramesTakeNoPart) {
  // Frame 1 would be a maximum, but frames 0..1 are skipped: frame 2 is then the first frame.
  const std::vector<double> gv = {1, 9, 2, 5, 1};
  const auto k = extract_gv_keyposes(gv, 2, 1.0, GvKeyposeSettings::literal(ExtremaSelection::maxima));
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].frame, 3u);
}

TEST(GvKeyposes, DenoisingRemovesJitterButKeepsThePeriod) {
  // 120 fps, a peak every second for 10 s, jitter that makes hundreds of raw extrema.
  const std::vector<double> gv = periodic_gv(1200, 120, 0.01, 4);
  const auto literal = extract_gv_keyposes(gv, 0, 1.0 / 120, GvKeyposeSettings::literal(ExtremaSelection::maxima));
  const auto denoised = extract_gv_keyposes(gv, 0, 1.0 / 120, GvKeyposeSettings{});
  EXPECT_GT(literal.size(), 100u);
  // Peaks at 1 s .. 9 s (0 s and 10 s are at the ends).
  ASSERT_EQ(denoised.size(), 9u);
  for (std::size_t i = 0; i < denoised.size(); ++i) {
    EXPECT_NEAR(denoised[i].time, static_cast<double>(i + 1), 0.05);
    EXPECT_EQ(denoised[i].kind, KeyposeKind::maximum);
  }
}

TEST(GvKeyposes, ProminenceIsUnitFree) {
  // Scaling the body by c multiplies GV by c^6: ln GV shifts, extrema and prominences do not.
  const std::vector<double> gv = periodic_gv(600, 100, 0.02, 9);
  std::vector<double> scaled(gv);
  for (double& g : scaled) g *= std::pow(2.54, 6);
  const auto a = extract_gv_keyposes(gv, 0, 0.01, GvKeyposeSettings{ExtremaSelection::both, 0.03, 0.05});
  const auto b = extract_gv_keyposes(scaled, 0, 0.01, GvKeyposeSettings{ExtremaSelection::both, 0.03, 0.05});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].frame, b[i].frame);
    EXPECT_NEAR(a[i].prominence, b[i].prominence, 1e-9);
  }
}

TEST(GvKeyposes, DegenerateFramesGiveFiniteLogs) {
  const std::vector<double> gv = {0, 1, 0, 2, 0};
  for (double v : log_generalized_variance(gv)) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(extract_gv_keyposes(gv, 0, 1, GvKeyposeSettings::literal(ExtremaSelection::minima)).size(), 1u);
}

TEST(GvKeyposes, EmptyAndTinyInputs) {
  EXPECT_TRUE(extract_gv_keyposes({}, 0, 1, GvKeyposeSettings{}).empty());
  const std::vector<double> two = {1, 2};
  EXPECT_TRUE(extract_gv_keyposes(two, 0, 1, GvKeyposeSettings{}).empty());
  EXPECT_TRUE(extract_gv_keyposes(two, 5, 1, GvKeyposeSettings{}).empty());
}

}  // namespace
}  // namespace keypose
