// Gaussian smoothing of a sampled signal.
#pragma once

#include <span>
#include <vector>

namespace keypose {

/// Convolves `signal` with a normalised Gaussian of standard deviation `sigma_samples`,
/// truncated at 4 sigma. The signal is mirrored at both ends (d c b a | a b c d), so a
/// constant stays constant and no step is invented at the borders.
/// sigma_samples <= 0 returns the signal unchanged.
[[nodiscard]] std::vector<double> gaussian_smooth(std::span<const double> signal,
                                                  double sigma_samples);

}  // namespace keypose
