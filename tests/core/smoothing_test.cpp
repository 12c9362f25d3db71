#include "keypose/core/smoothing.hpp"

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(GaussianSmooth, ZeroSigmaIsIdentity) {
  const std::vector<double> s = {1, 5, 2, 8};
  EXPECT_EQ(gaussian_smooth(s, 0), s);
}

TEST(GaussianSmooth, ConstantStaysConstantUpToTheEnds) {
  const std::vector<double> s(50, 3.25);
  for (double v : gaussian_smooth(s, 4.0)) EXPECT_NEAR(v, 3.25, 1e-12);
}

TEST(GaussianSmooth, LinearRampIsKeptInTheInterior) {
  std::vector<double> s(100);
  std::iota(s.begin(), s.end(), 0.0);
  const std::vector<double> out = gaussian_smooth(s, 3.0);
  for (std::size_t i = 15; i < 85; ++i) EXPECT_NEAR(out[i], s[i], 1e-9);
}

TEST(GaussianSmooth, ReducesWhiteNoiseVarianceAsTheoryPredicts) {
  // For white noise, a Gaussian of sigma s (in samples) leaves variance 1 / (2 sqrt(pi) s).
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> s(20000);
  for (double& v : s) v = n(rng);
  const double sigma = 5;
  const std::vector<double> out = gaussian_smooth(s, sigma);
  double var = 0;
  for (std::size_t i = 100; i + 100 < out.size(); ++i) var += out[i] * out[i];
  var /= static_cast<double>(out.size() - 200);
  EXPECT_NEAR(var, 1.0 / (2 * std::sqrt(M_PI) * sigma), 0.01);
}

TEST(GaussianSmooth, ShortSignalLongerThanKernelRadiusIsSafe) {
  const std::vector<double> s = {1, 2, 3};
  const std::vector<double> out = gaussian_smooth(s, 10);
  ASSERT_EQ(out.size(), 3u);
  for (double v : out) EXPECT_NEAR(v, 2.0, 0.2);
}

TEST(GaussianSmooth, IsTheDefiningSumBitForBitAtEveryLength) {
  // The definition, term by term in kernel order, every sample through the mirror; the
  // vectorised inside, block by block in place, must give exactly these numbers (no FMA, the
  // same order).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-50, 50);
  for (const double sigma : {0.4, 2.0, 6.0}) {
    const std::vector<double> kernel = gaussian_kernel(sigma);
    const auto radius = static_cast<std::ptrdiff_t>(kernel.size() / 2);
    std::vector<std::ptrdiff_t> lengths;
    for (std::ptrdiff_t n = 2; n <= 110; ++n) lengths.push_back(n);
    // Around the block size of the in-place inside (1024), and several blocks.
    for (std::ptrdiff_t n : {1000, 1040, 1041, 1042, 1072, 1073, 2100, 3001}) lengths.push_back(n);
    for (const std::ptrdiff_t n : lengths) {
      std::vector<double> s(static_cast<std::size_t>(n));
      for (double& v : s) v = u(rng);
      const std::vector<double> out = gaussian_smooth(s, sigma);
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        double sum = 0;
        for (std::ptrdiff_t k = -radius; k <= radius; ++k)
          sum += kernel[static_cast<std::size_t>(k + radius)] * s[mirrored_index(i + k, n)];
        ASSERT_EQ(out[i], sum) << "sigma " << sigma << ", n " << n << ", i " << i;
      }
    }
  }
}

}  // namespace
}  // namespace keypose
