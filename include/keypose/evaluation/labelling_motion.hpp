// The joint trajectories that ground-truth labelling rules look at: the 16 body points plus
// the pelvis and both hips, in world coordinates, for every frame of a motion file.
//
// Deliberately independent of the keypose extractor: it reads the file and runs forward
// kinematics itself, and never computes the generalized variance, so no label can be
// derived from the signal that is being evaluated.
//
// Conventions: y is vertical (up), as in every CMU file; positions are in the length unit the
// reader gives (inches for CMU ASF/AMC; whatever the file uses for BVH). Rules stay unit-free
// by dividing by body_height.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "keypose/core/body_points.hpp"
#include "keypose/core/error.hpp"
#include "keypose/core/frame_source.hpp"
#include "keypose/core/geometry.hpp"
#include "keypose/readers/motion_file.hpp"

namespace keypose {

/// The tracks a labelling rule may use: the 16 body points in BodyPoint order, then these.
enum class Track : int {
  pelvis = static_cast<int>(body_point_count),  ///< The lowest common ancestor of both knee joints (ASF root, BVH Hips).
  left_hip,                                     ///< The joint whose bone ends at the left knee (femur start).
  right_hip,
};
inline constexpr std::size_t track_count = body_point_count + 3;

[[nodiscard]] constexpr std::size_t track_index(BodyPoint p) { return static_cast<std::size_t>(p); }
[[nodiscard]] constexpr std::size_t track_index(Track t) { return static_cast<std::size_t>(t); }
[[nodiscard]] std::string track_name(std::size_t track);  ///< "left_ankle", "pelvis", ...

struct LabellingMotion {
  MotionHeader header;
  std::size_t frame_count = 0;
  /// Frames [0, first_frame) are a leading T-pose or rest pose (core/rest_pose.hpp), which no
  /// rule labels. Frame numbers stay those of the file.
  std::size_t first_frame = 0;
  std::string skip_reason;
  double body_height = 0;           ///< Median over frames of head height above the lower ankle.
  std::vector<Vec3> positions;      ///< frame_count x track_count.
  Warnings warnings;

  [[nodiscard]] const Vec3& at(std::size_t frame, std::size_t track) const {
    return positions[frame * track_count + track];
  }
  [[nodiscard]] double frame_time() const { return header.frame_time; }
};

/// Reads `path` (BVH, or AMC with its ASF), maps the body points (missing fingers/toes are
/// substituted), and computes every track of every frame. Fails on unreadable files and on
/// rigs whose head is not above their ankles along +y.
[[nodiscard]] Result<LabellingMotion> load_labelling_motion(const std::string& path, const MotionOpenOptions& options);

}  // namespace keypose
