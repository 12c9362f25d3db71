#include "keypose/methods/chord_search.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace keypose {

namespace {

constexpr std::size_t block_poses = 16;
/// Rounding in a bound and in a distance is far below this, relative to the bound and to the
/// largest coordinate: a block is skipped only when even its bound so widened is below the
/// farthest distance found.
constexpr double bound_slack = 1e-9;

double euclidean(const double* x, const double* y, std::size_t n) {
  double s = 0;
  for (std::size_t c = 0; c < n; ++c) s += (x[c] - y[c]) * (x[c] - y[c]);
  return std::sqrt(s);
}

/// Euclidean distance of x from the segment [p, p + v] (length2 = |v|^2).
double to_segment(const double* x, const double* p, const double* v, double length2, std::size_t n) {
  double along = 0;
  for (std::size_t c = 0; c < n; ++c) along += (x[c] - p[c]) * v[c];
  const double t = length2 > 0 ? std::clamp(along / length2, 0.0, 1.0) : 0.0;
  double s = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const double r = x[c] - p[c] - t * v[c];
    s += r * r;
  }
  return std::sqrt(s);
}

}  // namespace

std::string_view to_string(ChordDistance distance) { return distance == ChordDistance::segment ? "segment" : "time"; }

double chord_distance(const PoseTrajectory& trajectory, std::size_t a, std::size_t b, std::size_t i,
                      ChordDistance distance) {
  const std::span<const double> pa = trajectory.pose(a);
  const std::span<const double> pb = trajectory.pose(b);
  const std::span<const double> p = trajectory.pose(i);
  double t = 0;
  if (distance == ChordDistance::time) {
    t = b > a ? static_cast<double>(i - a) / static_cast<double>(b - a) : 0.0;
  } else {
    double along = 0, length2 = 0;
    for (std::size_t c = 0; c < p.size(); ++c) {
      const double v = pb[c] - pa[c];
      along += (p[c] - pa[c]) * v;
      length2 += v * v;
    }
    t = length2 > 0 ? std::clamp(along / length2, 0.0, 1.0) : 0.0;
  }
  double sum = 0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    const double r = p[c] - pa[c] - t * (pb[c] - pa[c]);
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(trajectory.point_count));
}

ChordSearch::ChordSearch(const PoseTrajectory& trajectory) : trajectory_(trajectory) {
  const std::size_t dim = trajectory.dimension(), blocks = trajectory.pose_count / block_poses;
  centres_.assign(blocks * dim, 0.0);
  radii_.assign(blocks, 0.0);
  double largest = 0;
  for (double x : trajectory.coordinates) largest = std::max(largest, std::abs(x));
  absolute_slack_ = bound_slack * largest * std::sqrt(static_cast<double>(dim));
  for (std::size_t k = 0; k < blocks; ++k) {
    double* centre = centres_.data() + k * dim;
    for (std::size_t i = k * block_poses; i < (k + 1) * block_poses; ++i) {
      const double* p = trajectory.coordinates.data() + i * dim;
      for (std::size_t c = 0; c < dim; ++c) centre[c] += p[c];
    }
    for (std::size_t c = 0; c < dim; ++c) centre[c] /= static_cast<double>(block_poses);
    for (std::size_t i = k * block_poses; i < (k + 1) * block_poses; ++i)
      radii_[k] = std::max(radii_[k], euclidean(trajectory.coordinates.data() + i * dim, centre, dim));
  }
}

ChordFarthest ChordSearch::farthest(std::size_t a, std::size_t b, ChordDistance distance) const {
  ChordFarthest out{a, -1};
  if (b < a + 2) return out;
  const PoseTrajectory& t = trajectory_;
  const std::size_t dim = t.dimension();
  auto scan = [&](std::size_t from, std::size_t to) {  // poses [from, to), every one
    for (std::size_t i = from; i < to; ++i) {
      const double d = chord_distance(t, a, b, i, distance);
      if (d > out.distance || (d == out.distance && i < out.index)) out = {i, d};
    }
  };
  // Whole blocks inside (a, b); the poses before and after them are scanned.
  const std::size_t first_block = (a + 1 + block_poses - 1) / block_poses, end_block = b / block_poses;
  if (end_block <= first_block + 1) {
    scan(a + 1, b);
    return out;
  }
  scan(a + 1, first_block * block_poses);
  scan(end_block * block_poses, b);

  const double* pa = t.coordinates.data() + a * dim;
  const double* pb = t.coordinates.data() + b * dim;
  std::vector<double> v(dim);
  double length2 = 0;
  for (std::size_t c = 0; c < dim; ++c) {
    v[c] = pb[c] - pa[c];
    length2 += v[c] * v[c];
  }
  std::vector<double> at(dim);
  auto chord_at = [&](std::size_t i) {  // the time chord's pose at i
    const double u = static_cast<double>(i - a) / static_cast<double>(b - a);
    for (std::size_t c = 0; c < dim; ++c) at[c] = pa[c] + u * v[c];
    return at.data();
  };
  const double per_point = 1.0 / std::sqrt(static_cast<double>(t.point_count));
  bounds_.resize(end_block - first_block);
  std::size_t widest = 0;
  for (std::size_t k = first_block; k < end_block; ++k) {
    const double* centre = centres_.data() + k * dim;
    double reach = 0;
    if (distance == ChordDistance::time) {
      reach = euclidean(centre, chord_at(k * block_poses), dim);
      reach = std::max(reach, euclidean(centre, chord_at((k + 1) * block_poses - 1), dim));
    } else {
      reach = to_segment(centre, pa, v.data(), length2, dim);
    }
    double& bound = bounds_[k - first_block];
    bound = ((reach + radii_[k]) * (1 + bound_slack) + absolute_slack_) * per_point;
    if (bound > bounds_[widest]) widest = k - first_block;
  }
  // The block that may hold the farthest pose first, then the others in order, each read only
  // when its bound reaches the farthest distance found.
  scan((first_block + widest) * block_poses, (first_block + widest + 1) * block_poses);
  for (std::size_t k = first_block; k < end_block; ++k) {
    if (k - first_block == widest || bounds_[k - first_block] < out.distance) continue;
    scan(k * block_poses, (k + 1) * block_poses);
  }
  return out;
}

}  // namespace keypose
