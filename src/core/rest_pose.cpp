#include "keypose/core/rest_pose.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <cstdio>

namespace keypose {

namespace {

/// Root-mean-square distance between corresponding points of two frames.
double rms_distance(std::span<const double> a, std::span<const double> b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = a[i] - b[i];
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.size() / 3));
}

/// Root-mean-square distance of the points from their centroid: a body size.
double spread(std::span<const double> points) {
  const std::size_t n = points.size() / 3;
  double c[3] = {0, 0, 0};
  for (std::size_t j = 0; j < n; ++j)
    for (int k = 0; k < 3; ++k) c[k] += points[3 * j + k];
  for (double& v : c) v /= static_cast<double>(n);
  double sum = 0;
  for (std::size_t j = 0; j < n; ++j)
    for (int k = 0; k < 3; ++k) sum += (points[3 * j + k] - c[k]) * (points[3 * j + k] - c[k]);
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace

std::optional<std::string> detect_leading_rest_pose(std::span<const double> frames, std::size_t points_per_frame) {
  const std::size_t stride = 3 * points_per_frame;
  if (stride == 0) return std::nullopt;
  const std::size_t count = std::min(frames.size() / stride, rest_pose_window + 1);
  if (count < 3) return std::nullopt;
  auto frame = [&](std::size_t f) { return frames.subspan(f * stride, stride); };

  const double jump = rms_distance(frame(0), frame(1));
  std::vector<double> steps;
  for (std::size_t f = 1; f + 1 < count; ++f) steps.push_back(rms_distance(frame(f), frame(f + 1)));
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double typical = steps[steps.size() / 2];
  const double size = spread(frame(1));
  if (size <= 0) return std::nullopt;
  const double relative = jump / size;
  const double ratio = typical > 0 ? jump / typical : INFINITY;
  if (relative > 0.05 && ratio > 10) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "frame 0 is a rest pose (T-pose): the body points jump %.0f%% of the body's size "
                  "to frame 1, %.0f times the median motion between the next frames",
                  100 * relative, ratio);
    return std::string(text);
  }
  return std::nullopt;
}

}  // namespace keypose
