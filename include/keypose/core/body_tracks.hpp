// Per-frame world positions of body landmarks ("tracks"): the GV's body points and, when a
// consumer asks for them, the pelvis and both hips. One FK pass fills them (motion_analysis.hpp);
// the GV, the labelling rules, the pictures and the methods all read the same store.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "keypose/core/body_points.hpp"
#include "keypose/core/geometry.hpp"
#include "keypose/core/skeleton.hpp"

namespace keypose {

/// The 16 body points, with the same values as BodyPoint, then three landmarks of the legs.
enum class BodyTrack : int {
  head,
  neck,
  left_shoulder,
  right_shoulder,
  left_elbow,
  right_elbow,
  left_wrist,
  right_wrist,
  left_finger,
  right_finger,
  left_knee,
  right_knee,
  left_ankle,
  right_ankle,
  left_toe,
  right_toe,
  pelvis,    ///< The lowest common ancestor of both knee joints (ASF root, BVH Hips).
  left_hip,  ///< The joint the left knee hangs from (the femur's start).
  right_hip,
};
inline constexpr std::size_t body_track_count = body_point_count + 3;

[[nodiscard]] constexpr BodyTrack body_track(BodyPoint point) { return static_cast<BodyTrack>(point); }
[[nodiscard]] constexpr std::size_t track_index(BodyTrack track) { return static_cast<std::size_t>(track); }
[[nodiscard]] std::string_view body_track_name(BodyTrack track);  ///< "left_ankle", "pelvis", ...

/// Every track with the track it hangs from in a body, parents first: the chain a body made of
/// points is built on (core/point_analysis.hpp, core/marker_body_source.hpp).
struct TrackLink {
  BodyTrack track;
  std::optional<BodyTrack> parent;
};
inline constexpr std::array<TrackLink, body_track_count> body_chain = {{
    {BodyTrack::pelvis, std::nullopt},
    {BodyTrack::neck, BodyTrack::pelvis},
    {BodyTrack::head, BodyTrack::neck},
    {BodyTrack::left_shoulder, BodyTrack::neck},
    {BodyTrack::left_elbow, BodyTrack::left_shoulder},
    {BodyTrack::left_wrist, BodyTrack::left_elbow},
    {BodyTrack::left_finger, BodyTrack::left_wrist},
    {BodyTrack::right_shoulder, BodyTrack::neck},
    {BodyTrack::right_elbow, BodyTrack::right_shoulder},
    {BodyTrack::right_wrist, BodyTrack::right_elbow},
    {BodyTrack::right_finger, BodyTrack::right_wrist},
    {BodyTrack::left_hip, BodyTrack::pelvis},
    {BodyTrack::left_knee, BodyTrack::left_hip},
    {BodyTrack::left_ankle, BodyTrack::left_knee},
    {BodyTrack::left_toe, BodyTrack::left_ankle},
    {BodyTrack::right_hip, BodyTrack::pelvis},
    {BodyTrack::right_knee, BodyTrack::right_hip},
    {BodyTrack::right_ankle, BodyTrack::right_knee},
    {BodyTrack::right_toe, BodyTrack::right_ankle},
}};

/// The joint of the nearest track above `track` in body_chain that has one (`joint_of`: the
/// joint of each track, -1 for none), or -1.
[[nodiscard]] int chain_parent_joint(BodyTrack track, const std::array<int, body_track_count>& joint_of);

/// The skeleton joints of the pelvis and hip landmarks, found from the mapped knees; nullopt
/// for a landmark whose knee is not mapped (dropped).
struct LandmarkJoints {
  std::optional<int> pelvis, left_hip, right_hip;
};
[[nodiscard]] LandmarkJoints find_landmark_joints(const Skeleton& skeleton, const BodyPointMapping& mapping);

/// frames x columns x 3 positions (world axes, the file's length unit). The columns are the
/// GV's body points first, in BodyPoint order (`point_count()` of them), then landmarks.
class BodyTracks {
 public:
  BodyTracks() = default;
  /// `points`: the GV's body points in BodyPoint order; `landmarks`: the further columns.
  BodyTracks(std::span<const BodyPoint> points, std::span<const BodyTrack> landmarks);

  [[nodiscard]] std::size_t frame_count() const { return stride_ == 0 ? 0 : positions_.size() / stride_; }
  [[nodiscard]] std::size_t point_count() const { return point_count_; }
  [[nodiscard]] const std::vector<BodyTrack>& columns() const { return columns_; }
  [[nodiscard]] bool empty() const { return positions_.empty(); }

  /// Whether the track is stored (a dropped body point or a landmark nobody asked for is not).
  [[nodiscard]] bool has(BodyTrack track) const { return column_[track_index(track)] >= 0; }
  /// Precondition: has(track) and frame < frame_count().
  [[nodiscard]] Vec3 position(std::size_t frame, BodyTrack track) const {
    const double* p = positions_.data() + frame * stride_ + 3 * static_cast<std::size_t>(column_[track_index(track)]);
    return {p[0], p[1], p[2]};
  }
  /// The GV's body points of one frame: point_count() x 3 coordinates.
  [[nodiscard]] std::span<const double> frame_points(std::size_t frame) const {
    return std::span<const double>(positions_).subspan(frame * stride_, 3 * point_count_);
  }
  /// Every column of one frame.
  [[nodiscard]] std::span<const double> frame(std::size_t frame) const {
    return std::span<const double>(positions_).subspan(frame * stride_, stride_);
  }

  /// Appends one frame: columns().size() x 3 coordinates.
  void append(std::span<const double> row) { positions_.insert(positions_.end(), row.begin(), row.end()); }
  void reserve(std::size_t values) { positions_.reserve(values); }

 private:
  std::vector<BodyTrack> columns_;
  std::array<int, body_track_count> column_{};
  std::size_t point_count_ = 0;
  std::size_t stride_ = 0;
  std::vector<double> positions_;
};

}  // namespace keypose
