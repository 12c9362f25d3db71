// The noise level of a signal, estimated from the signal itself.
#pragma once

#include <span>

namespace keypose {

/// 1.4826 x the median absolute deviation from the median: the standard deviation of Gaussian
/// noise, unaffected by a minority of outliers (a few large residuals at real events).
/// 0 for an empty span.
[[nodiscard]] double robust_sigma(std::span<const double> values);

/// The factor by which gaussian_smooth with sigma `sigma_samples` scales the standard deviation
/// of white noise (away from the mirrored ends): the root of the sum of the squared weights of
/// its kernel, about 1 / sqrt(2 sqrt(pi) sigma) for sigma of a few samples or more.
/// 1 for sigma_samples <= 0 (no smoothing).
[[nodiscard]] double gaussian_noise_gain(double sigma_samples);

}  // namespace keypose
