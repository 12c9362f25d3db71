// Detecting a T-pose or rest pose put in front of the motion (every cgspeed BVH has one):
// it is an extreme of GV and must not become a keypose.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace keypose {

/// Frames of body points used by the test (frame 0 plus this many).
inline constexpr std::size_t rest_pose_window = 120;

/// Decides from the body points of the first frames (frames x points x 3) whether frame 0
/// is a rest pose that does not belong to the motion. The test: the points jump from
/// frame 0 to frame 1 by more than 5 % of the body's size and by more than 10 times the
/// median frame-to-frame motion of the following frames. Motion capture at 24 fps or more
/// never moves like that between two frames; a pasted-in T-pose always does.
/// Returns the reason when it is one, nullopt otherwise.
[[nodiscard]] std::optional<std::string> detect_leading_rest_pose(std::span<const double> frames,
                                                                  std::size_t points_per_frame);

}  // namespace keypose
