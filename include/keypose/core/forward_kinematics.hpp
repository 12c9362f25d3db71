// World positions of joints from one frame of channel values: one forward loop over a
// parent-index array. The object is the workspace; build it once per skeleton.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "keypose/core/geometry.hpp"
#include "keypose/core/motion.hpp"
#include "keypose/core/skeleton.hpp"

namespace keypose {

class ForwardKinematics {
 public:
  /// Computes every joint and end point, in skeleton order.
  explicit ForwardKinematics(const Skeleton& skeleton);
  /// Computes only `points` (joint indices, output in that order), visiting just their
  /// ancestors and skipping rotations nobody needs.
  ForwardKinematics(const Skeleton& skeleton, std::span<const int> points);

  [[nodiscard]] std::size_t point_count() const { return outputs_.size(); }

  /// Writes point_count() x 3 world coordinates (file length units) into `out`.
  /// `frame` holds skeleton.channel_count() values. Never allocates.
  void compute(std::span<const double> frame, std::span<double> out);

 private:
  struct ChannelRef {
    int value_index;
    Axis axis;
  };
  struct Step {
    int joint = 0;
    int parent = -1;
    bool need_rotation = false;
    bool replace_positions = true;
    Vec3 offset;
    std::vector<ChannelRef> positions;
    std::vector<ChannelRef> rotations;  ///< In intrinsic composition order.
    bool has_axis_frame = false;
    bool translate_in_axis_frame = false;
    Mat3 axis_frame;
    Mat3 axis_frame_inverse;
  };

  void compile(const Skeleton& skeleton, std::span<const int> points);

  std::vector<Step> steps_;
  std::vector<int> outputs_;
  std::vector<Mat3> world_rotation_;  ///< Indexed by joint.
  std::vector<Vec3> world_position_;  ///< Indexed by joint.
  double angle_to_radians_ = 1;
};

/// frames x joints x 3 world positions of every joint of every frame, one contiguous buffer.
[[nodiscard]] std::vector<double> forward_kinematics_all(const Motion& motion);

}  // namespace keypose
