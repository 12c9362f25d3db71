#include "keypose/core/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "vector_clones.hpp"

namespace keypose {

namespace {

typedef double Lanes __attribute__((vector_size(64)));  ///< Eight doubles, lane by lane (as in pose_speed_tracks.cpp).

/// out[i] = the sum over k of kernel[k] x[i + k] for i in [0, count), added in k order from 0:
/// eight outputs at a time, one per lane, each with the plain loop's terms in its order (no
/// FMA: core builds with -ffp-contract=off), so every clone gives the plain loop's numbers.
KEYPOSE_VECTOR_CLONES void windowed_sums(const double* x, const double* kernel, std::size_t taps, std::size_t count,
                                         double* __restrict out) {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    Lanes sum = {};
    for (std::size_t k = 0; k < taps; ++k) {
      Lanes v;
      std::memcpy(&v, x + i + k, sizeof v);
      sum += kernel[k] * v;
    }
    std::memcpy(out + i, &sum, sizeof sum);
  }
  for (; i < count; ++i) {
    double sum = 0;
    for (std::size_t k = 0; k < taps; ++k) sum += kernel[k] * x[i + k];
    out[i] = sum;
  }
}

}  // namespace

std::ptrdiff_t mirrored_index(std::ptrdiff_t i, std::ptrdiff_t n) {
  const std::ptrdiff_t period = 2 * n;
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - 1 - i;
}

std::vector<double> gaussian_kernel(double sigma_samples) {
  const auto radius = static_cast<std::ptrdiff_t>(std::ceil(4.0 * sigma_samples));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double total = 0;
  for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
    const double x = static_cast<double>(k) / sigma_samples;
    kernel[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * x * x);
    total += kernel[static_cast<std::size_t>(k + radius)];
  }
  for (double& w : kernel) w /= total;
  return kernel;
}

std::vector<double> gaussian_smooth(std::span<const double> signal, double sigma_samples) {
  std::vector<double> out(signal.begin(), signal.end());
  if (sigma_samples <= 0 || signal.size() < 2) return out;
  const std::vector<double> kernel = gaussian_kernel(sigma_samples);
  const auto radius = static_cast<std::ptrdiff_t>(kernel.size() / 2);

  const auto n = static_cast<std::ptrdiff_t>(signal.size());
  // Inside [lo, hi): no mirroring, the same terms in the same order, eight at a time.
  const std::ptrdiff_t lo = std::min(radius, n), hi = std::max(lo, n - radius);
  if (hi > lo) {
    windowed_sums(signal.data() + (lo - radius), kernel.data(), kernel.size(), static_cast<std::size_t>(hi - lo),
                  out.data() + lo);
  }
  auto mirrored_sum = [&](std::ptrdiff_t i) {
    double sum = 0;
    for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
      sum += kernel[static_cast<std::size_t>(k + radius)] * signal[mirrored_index(i + k, n)];
    }
    return sum;
  };
  for (std::ptrdiff_t i = 0; i < lo; ++i) out[i] = mirrored_sum(i);
  for (std::ptrdiff_t i = hi; i < n; ++i) out[i] = mirrored_sum(i);
  return out;
}

}  // namespace keypose
