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
  const std::size_t dim = trajectory.dimension();
  double largest = 0;
  for (double x : trajectory.coordinates) largest = std::max(largest, std::abs(x));
  absolute_slack_ = bound_slack * largest * std::sqrt(static_cast<double>(dim));
  for (std::size_t poses = block_poses; poses <= trajectory.pose_count; poses *= block_poses) {
    Level level;
    level.poses = poses;
    const std::size_t units = trajectory.pose_count / poses;
    level.centres.assign(units * dim, 0.0);
    level.radii.assign(units, 0.0);
    for (std::size_t k = 0; k < units; ++k) {
      double* centre = level.centres.data() + k * dim;
      for (std::size_t i = k * poses; i < (k + 1) * poses; ++i) {
        const double* p = trajectory.coordinates.data() + i * dim;
        for (std::size_t c = 0; c < dim; ++c) centre[c] += p[c];
      }
      for (std::size_t c = 0; c < dim; ++c) centre[c] /= static_cast<double>(poses);
      for (std::size_t i = k * poses; i < (k + 1) * poses; ++i)
        level.radii[k] = std::max(level.radii[k], euclidean(trajectory.coordinates.data() + i * dim, centre, dim));
    }
    levels_.push_back(std::move(level));
  }
}

ChordFarthest ChordSearch::farthest(std::size_t a, std::size_t b, ChordDistance distance) const {
  ChordFarthest out{a, -1};
  if (b < a + 2) return out;
  const PoseTrajectory& t = trajectory_;
  const std::size_t dim = t.dimension();
  const double* pa = t.coordinates.data() + a * dim;
  const double* pb = t.coordinates.data() + b * dim;
  std::vector<double> v(dim), at(dim);
  double length2 = 0;
  for (std::size_t c = 0; c < dim; ++c) {
    v[c] = pb[c] - pa[c];
    length2 += v[c] * v[c];
  }
  auto chord_at = [&](std::size_t i) {  // the time chord's pose at i
    const double u = static_cast<double>(i - a) / static_cast<double>(b - a);
    for (std::size_t c = 0; c < dim; ++c) at[c] = pa[c] + u * v[c];
    return at.data();
  };
  const double per_point = 1.0 / std::sqrt(static_cast<double>(t.point_count));
  // The largest chord_distance() any pose of unit k of `level` can have.
  auto bound = [&](const Level& level, std::size_t k) {
    const double* centre = level.centres.data() + k * dim;
    double reach = 0;
    if (distance == ChordDistance::time) {
      reach = euclidean(centre, chord_at(k * level.poses), dim);
      reach = std::max(reach, euclidean(centre, chord_at((k + 1) * level.poses - 1), dim));
    } else {
      reach = to_segment(centre, pa, v.data(), length2, dim);
    }
    return ((reach + level.radii[k]) * (1 + bound_slack) + absolute_slack_) * per_point;
  };
  auto scan = [&](std::size_t from, std::size_t to) {  // poses [from, to), every one
    for (std::size_t i = from; i < to; ++i) {
      const double d = chord_distance(t, a, b, i, distance);
      if (d > out.distance || (d == out.distance && i < out.index)) out = {i, d};
    }
  };
  // Poses [from, to) of (a, b): the whole units of level L inside them, the unit that may hold
  // the farthest pose first, then the others in order, each read (at the level below) only when
  // its bound reaches the farthest distance found; the poses beside them at the level below.
  auto visit = [&](auto& self, std::size_t level, std::size_t from, std::size_t to) -> void {
    if (level == 0) return scan(from, to);
    const Level& l = levels_[level - 1];
    const std::size_t first = (from + l.poses - 1) / l.poses, end = to / l.poses;
    if (end <= first + 1) return self(self, level - 1, from, to);
    self(self, level - 1, from, first * l.poses);
    self(self, level - 1, end * l.poses, to);
    std::vector<double>& bounds = bounds_[level - 1];
    bounds.resize(end - first);
    std::size_t widest = 0;
    for (std::size_t k = first; k < end; ++k) {
      bounds[k - first] = bound(l, k);
      if (bounds[k - first] > bounds[widest]) widest = k - first;
    }
    self(self, level - 1, (first + widest) * l.poses, (first + widest + 1) * l.poses);
    for (std::size_t k = first; k < end; ++k) {
      if (k - first != widest && !(bounds[k - first] < out.distance))
        self(self, level - 1, k * l.poses, (k + 1) * l.poses);
    }
  };
  bounds_.resize(levels_.size());
  visit(visit, levels_.size(), a + 1, b);
  return out;
}

}  // namespace keypose
