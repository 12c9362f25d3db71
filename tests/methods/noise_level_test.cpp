#include "keypose/methods/noise_level.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "keypose/core/smoothing.hpp"

namespace keypose {
namespace {

std::vector<double> gaussian_noise(std::size_t n, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> d(0, sigma);
  std::vector<double> out(n);
  for (double& x : out) x = d(rng);
  return out;
}

double standard_deviation(std::span<const double> x) {
  double mean = 0, sq = 0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  for (double v : x) sq += (v - mean) * (v - mean);
  return std::sqrt(sq / static_cast<double>(x.size() - 1));
}

TEST(RobustSigma, IsTheStandardDeviationOfGaussianNoise) {
  EXPECT_NEAR(robust_sigma(gaussian_noise(20000, 2.0, 1)), 2.0, 0.05);
  EXPECT_EQ(robust_sigma({}), 0);
  const std::vector<double> constant(10, 4.0);
  EXPECT_EQ(robust_sigma(constant), 0);
}

TEST(RobustSigma, IgnoresAMinorityOfOutliers) {
  std::vector<double> x = gaussian_noise(20000, 1.0, 2);
  for (std::size_t i = 0; i < x.size(); i += 10) x[i] = 1000;  // 10 % wild values
  EXPECT_NEAR(robust_sigma(x), 1.0, 0.15);
  EXPECT_GT(standard_deviation(x), 100);  // what a plain standard deviation would say
}

TEST(GaussianNoiseGain, MatchesSmoothedWhiteNoise) {
  for (double sigma : {1.5, 3.0, 6.0}) {
    const std::vector<double> noise = gaussian_noise(40000, 1.0, 3);
    const std::vector<double> smooth = gaussian_smooth(noise, sigma);
    const std::span<const double> interior = std::span<const double>(smooth).subspan(100, smooth.size() - 200);
    EXPECT_NEAR(standard_deviation(interior) / gaussian_noise_gain(sigma), 1.0, 0.03) << sigma;
  }
  EXPECT_NEAR(gaussian_noise_gain(8.0), 1.0 / std::sqrt(2 * std::sqrt(std::numbers::pi) * 8.0), 1e-3);
  EXPECT_EQ(gaussian_noise_gain(0), 1.0);
}

}  // namespace
}  // namespace keypose
