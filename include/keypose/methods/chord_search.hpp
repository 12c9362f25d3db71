// The pose farthest from a chord of the pose curve, the step that curve simplification and the
// error split (error_splits.hpp) repeat thousands of times on a long take.
//
// Scanning every pose of a segment reads the whole trajectory again for every split, and on a
// long periodic take the splits are lopsided (the farthest pose of a long segment is often near
// one of its ends), so the scans add up to hundreds of passes over memory. ChordSearch keeps a
// bounding sphere (centre and radius) of every unit of 16 consecutive poses, of every 16 such
// units, and so on up: a pose's distance from the chord is at most its unit centre's largest
// distance from the chord's part over the unit plus the unit's radius (the triangle inequality;
// the distance to a line or a segment is 1-Lipschitz, and a time chord moves along a straight
// line as i does, so over a unit its distance from the centre is largest at a unit end). Units
// whose bound is below the farthest distance found so far are not read. The answer is exact:
// the same pose and the same distance, to the last bit, as scanning every pose with
// chord_distance().
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "keypose/methods/pose_trajectory.hpp"

namespace keypose {

/// What "distance from the chord" means between keys a and b.
enum class ChordDistance {
  segment,  ///< To the nearest point of the straight segment from pose a to pose b (the
            ///< geometric curve simplification of Lim & Thalmann; time plays no part).
  time,     ///< To the pose linearly interpolated in time, p_a + (i - a)/(b - a) (p_b - p_a):
            ///< the error of Roberts et al.'s salient poses, so the greedy split is the
            ///< heuristic counterpart of their optimal selection.
};
[[nodiscard]] std::string_view to_string(ChordDistance distance);  ///< "segment" / "time"

/// Distance (RMS over points, length) of pose i from the chord between poses a and b.
/// Precondition: a <= i <= b < trajectory.pose_count.
[[nodiscard]] double chord_distance(const PoseTrajectory& trajectory, std::size_t a, std::size_t b, std::size_t i,
                                    ChordDistance distance);

/// A segment's farthest pose from its chord.
struct ChordFarthest {
  std::size_t index = 0;  ///< The earliest among equally far poses; a when there is none.
  double distance = -1;   ///< chord_distance() of it; -1 when no pose lies between a and b.
};

/// farthest() writes scratch space of its own: one search per thread.
class ChordSearch {
 public:
  /// Reads the trajectory once; it must outlive the search and not change.
  explicit ChordSearch(const PoseTrajectory& trajectory);

  /// The pose of (a, b) farthest from the chord between poses a and b, exactly as a scan of
  /// chord_distance() over a < i < b finds it. Precondition: a <= b < pose_count.
  [[nodiscard]] ChordFarthest farthest(std::size_t a, std::size_t b, ChordDistance distance) const;

 private:
  /// Bounding spheres of units of `poses` consecutive poses (16, 256, 4096 ...).
  struct Level {
    std::size_t poses = 0;
    std::vector<double> centres;  ///< Unit k's mean pose, units x 3J.
    std::vector<double> radii;    ///< Unit k's largest distance of a pose from its centre (Euclidean, 3J).
  };
  const PoseTrajectory& trajectory_;
  std::vector<Level> levels_;
  double absolute_slack_ = 0;                        ///< Added to every bound (chord_search.cpp).
  mutable std::vector<std::vector<double>> bounds_;  ///< Per level, farthest()'s scratch.
};

}  // namespace keypose
