#include "keypose/methods/noise_level.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace keypose {

namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

}  // namespace

double robust_sigma(std::span<const double> values) {
  if (values.empty()) return 0;
  std::vector<double> v(values.begin(), values.end());
  const double m = median(v);
  for (double& x : v) x = std::abs(x - m);
  return 1.4826 * median(std::move(v));
}

double gaussian_noise_gain(double sigma_samples) {
  if (sigma_samples <= 0) return 1.0;
  // The kernel of gaussian_smooth: truncated at 4 sigma, normalised.
  const auto radius = static_cast<long>(std::ceil(4.0 * sigma_samples));
  double sum = 0, sum_squares = 0;
  for (long k = -radius; k <= radius; ++k) {
    const double x = static_cast<double>(k) / sigma_samples;
    const double w = std::exp(-0.5 * x * x);
    sum += w;
    sum_squares += w * w;
  }
  return std::sqrt(sum_squares) / sum;
}

}  // namespace keypose
