#include "keypose/methods/error_splits.hpp"

#include <algorithm>
#include <queue>
#include <tuple>

namespace keypose {

namespace {

struct Segment {
  std::size_t a = 0, b = 0;  ///< Keys at both ends.
  std::size_t farthest = 0;  ///< The pose farthest from the chord (the earliest among equals).
  double distance = -1;      ///< Its distance; -1 for a segment with no interior pose.
};

Segment measure(const ChordSearch& search, std::size_t a, std::size_t b, ChordDistance distance) {
  const ChordFarthest f = search.farthest(a, b, distance);
  return {a, b, f.index, f.distance};
}

/// Is x to be split after y: farther first, then the earlier segment.
struct SplitLater {
  bool operator()(const Segment& x, const Segment& y) const {
    return std::tie(x.distance, y.a) < std::tie(y.distance, x.a);
  }
};

}  // namespace

std::vector<ErrorSplit> split_by_error(const PoseTrajectory& trajectory, double epsilon,
                                       std::optional<std::size_t> max_splits, ChordDistance distance) {
  std::vector<ErrorSplit> out;
  const std::size_t n = trajectory.pose_count;
  if (n < 3) return out;
  const ChordSearch search(trajectory);
  std::priority_queue<Segment, std::vector<Segment>, SplitLater> pending;
  pending.push(measure(search, 0, n - 1, distance));
  while (!pending.empty() && (!max_splits || out.size() < *max_splits)) {
    const Segment s = pending.top();
    pending.pop();
    if (!(s.distance > epsilon)) break;  // the farthest of all is close enough: so is every other
    out.push_back({s.farthest, s.distance, out.size()});
    pending.push(measure(search, s.a, s.farthest, distance));
    pending.push(measure(search, s.farthest, s.b, distance));
  }
  std::sort(out.begin(), out.end(), [](const ErrorSplit& x, const ErrorSplit& y) { return x.index < y.index; });
  return out;
}

}  // namespace keypose
