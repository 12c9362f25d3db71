#include "keypose/core/generalized_variance.hpp"

#include <cassert>

namespace keypose {

Covariance3 covariance(std::span<const double> points) {
  const std::size_t count = points.size() / 3;
  assert(count >= 1 && points.size() % 3 == 0);
  double mx = 0, my = 0, mz = 0;
  for (std::size_t j = 0; j < count; ++j) {
    mx += points[3 * j];
    my += points[3 * j + 1];
    mz += points[3 * j + 2];
  }
  const double inv = 1.0 / static_cast<double>(count);
  mx *= inv;
  my *= inv;
  mz *= inv;
  Covariance3 s;
  for (std::size_t j = 0; j < count; ++j) {
    const double dx = points[3 * j] - mx;
    const double dy = points[3 * j + 1] - my;
    const double dz = points[3 * j + 2] - mz;
    s.xx += dx * dx;
    s.xy += dx * dy;
    s.xz += dx * dz;
    s.yy += dy * dy;
    s.yz += dy * dz;
    s.zz += dz * dz;
  }
  s.xx *= inv;
  s.xy *= inv;
  s.xz *= inv;
  s.yy *= inv;
  s.yz *= inv;
  s.zz *= inv;
  return s;
}

double determinant(const Covariance3& s) {
  // sigma_yx = sigma_xy etc.; written out term by term as in the paper.
  return s.xx * s.yy * s.zz + s.xy * s.yz * s.xz + s.xz * s.xy * s.yz - s.xx * s.yz * s.yz -
         s.xy * s.xy * s.zz - s.xz * s.yy * s.xz;
}

double generalized_variance(std::span<const double> points) {
  return determinant(covariance(points));
}

std::vector<double> generalized_variance_curve(std::span<const double> frames,
                                               std::size_t points_per_frame) {
  const std::size_t stride = 3 * points_per_frame;
  std::vector<double> out;
  if (stride == 0) return out;
  out.reserve(frames.size() / stride);
  for (std::size_t offset = 0; offset + stride <= frames.size(); offset += stride) {
    out.push_back(generalized_variance(frames.subspan(offset, stride)));
  }
  return out;
}

}  // namespace keypose
