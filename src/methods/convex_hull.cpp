#include "keypose/methods/convex_hull.hpp"

#include <cstdio>
#include <string>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace keypose {

namespace {

/// Qhull explains degenerate input at length on its error stream; the caller only needs the
/// exit code. Opened once; stdio locks it, so concurrent calls are safe.
std::FILE* qhull_messages() {
  static std::FILE* sink = std::fopen("/dev/null", "w");
  return sink;
}

/// One Qhull state per thread, reused from hull to hull. qh_new_qhull clears everything but
/// Qhull's memory manager (qh.qhmem) itself; qh_freeqhull(qh_ALL) returns every facet, vertex
/// and set to the manager's free lists, which the next hull takes from. So the manager's
/// set-up (qh_meminit, its size table and buffers) and the buffers' release happen once per
/// thread instead of once per hull, and the volumes are those of a fresh state.
class ReusedQhull {
 public:
  ReusedQhull() { reset(); }
  ~ReusedQhull() { release(); }
  ReusedQhull(const ReusedQhull&) = delete;
  ReusedQhull& operator=(const ReusedQhull&) = delete;

  qhT* get() { return &state_; }
  std::vector<coordT>& points() { return points_; }

  /// After a hull: free it, keeping the memory manager. After a failed hull (its build left
  /// by a long jump) the manager is released and set up again, so nothing it may have lost
  /// track of accumulates.
  void finish(bool failed) {
    qh_freeqhull(&state_, qh_ALL);
    if (failed) {
      release();
      reset();
    }
  }

 private:
  void reset() { qh_zero(&state_, qhull_messages()); }
  void release() {
    qh_freeqhull(&state_, qh_ALL);
    int long_left = 0, long_total = 0;
    qh_memfreeshort(&state_, &long_left, &long_total);
  }

  qhT state_;
  std::vector<coordT> points_;  ///< Qhull's input; its type is non-const.
};

}  // namespace

Result<double> convex_hull_volume(std::span<const double> points) {
  const std::size_t count = points.size() / 3;
  if (count < 4) return 0.0;
  // Qhull handles flat and collinear sets (exit code "singular") but not a single point
  // repeated, which it reports as an internal error.
  bool one_point = true;
  for (std::size_t i = 3; i < 3 * count && one_point; ++i) one_point = points[i] == points[i % 3];
  if (one_point) return 0.0;
  thread_local ReusedQhull reused;
  std::vector<coordT>& copy = reused.points();
  copy.assign(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(3 * count));
  char command[] = "qhull Qt";  // Qt: triangulated facets, for an exact sum of tetrahedra
  qhT* qh = reused.get();
  std::FILE* messages = qhull_messages();
  const int code = qh_new_qhull(qh, 3, static_cast<int>(count), copy.data(), False, command, nullptr, messages);
  double volume = 0;
  if (code == qh_ERRnone) {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  }
  reused.finish(code != qh_ERRnone);
  if (code == qh_ERRnone || code == qh_ERRsingular) return volume;  // singular: flat, no interior
  return make_error(ErrorKind::bad_input, {},
                    "Qhull failed on " + std::to_string(count) + " points with exit code " + std::to_string(code));
}

}  // namespace keypose
