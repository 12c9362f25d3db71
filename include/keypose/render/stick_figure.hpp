// A pose as a stick figure: the 16 body points plus the two hips, and the bones between them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "keypose/core/body_points.hpp"
#include "keypose/core/geometry.hpp"

namespace keypose {

/// The 16 body points, with the same values as BodyPoint, then the hips (the joints the
/// knees hang from) and the pelvis, which is the mid-point of the hips and never stored.
enum class FigureJoint : int {
  head, neck,
  left_shoulder, right_shoulder,
  left_elbow, right_elbow,
  left_wrist, right_wrist,
  left_finger, right_finger,
  left_knee, right_knee,
  left_ankle, right_ankle,
  left_toe, right_toe,
  left_hip, right_hip,
  pelvis,
};
inline constexpr std::size_t stored_figure_joint_count = 18;  ///< All but the pelvis.

[[nodiscard]] constexpr FigureJoint figure_joint(BodyPoint point) { return static_cast<FigureJoint>(point); }

enum class BodySide { centre, left, right };

/// Side of a joint: left_* and right_* by name; head, neck and pelvis are the centre.
[[nodiscard]] BodySide body_side(FigureJoint joint);

/// World positions of one pose (the motion's length unit and axes). Unknown joints (dropped
/// body points) are nullopt and their bones are not drawn.
struct StickFigurePose {
  std::array<std::optional<Vec3>, stored_figure_joint_count> joints;

  /// The stored joint, or for the pelvis the mid-point of the hips when both are known.
  [[nodiscard]] std::optional<Vec3> position(FigureJoint joint) const;
  void set(FigureJoint joint, Vec3 position) { joints[static_cast<std::size_t>(joint)] = position; }
};

struct FigureBone {
  FigureJoint from;
  FigureJoint to;
  BodySide side;  ///< Which colour it takes.
};

/// Head-neck-pelvis, pelvis to both hips, neck-shoulder-elbow-wrist-finger and
/// hip-knee-ankle-toe on each side: 18 bones.
[[nodiscard]] std::span<const FigureBone> figure_bones();

}  // namespace keypose
