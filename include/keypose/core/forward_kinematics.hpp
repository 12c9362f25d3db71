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
  // Rotations are kept in each joint's axis frame (ASF `axis` C): U_j = W_j * C_j, so that
  // U_j = U_parent * (C_parent^-1 * C_j) * L_j costs one matrix product per joint instead of
  // the two of W_parent * C_j * L_j * C_j^-1, and offsets are moved into the parent's axis
  // frame once, at compile time. Without axis frames (BVH) U is W.
  struct Step {
    int joint = 0;
    int parent = -1;
    bool need_rotation = false;
    bool replace_positions = true;
    bool translate_in_axis_frame = false;
    bool has_prefix = false;         ///< prefix is not the identity.
    bool parent_has_axis_frame = false;
    Vec3 offset;                     ///< In the parent's axis frame when there are no position channels.
    Mat3 prefix;                     ///< C_parent^-1 * C_j.
    Mat3 axis_frame;                 ///< C_j, for translations in the joint's axis frame.
    Mat3 parent_axis_inverse;        ///< C_parent^-1, for offsets moved by position channels.
    int first_position = 0, position_count = 0;  ///< Into channel_refs_.
    int first_rotation = 0, rotation_count = 0;  ///< Into channel_refs_, in intrinsic composition order.
  };

  void compile(const Skeleton& skeleton, std::span<const int> points);

  std::vector<Step> steps_;
  std::vector<ChannelRef> channel_refs_;
  std::vector<int> outputs_;
  std::vector<Mat3> axis_rotation_;   ///< U of each joint (see Step), indexed by joint.
  std::vector<Vec3> world_position_;  ///< Indexed by joint.
  double angle_to_radians_ = 1;
  bool angles_in_degrees_ = false;  ///< Then sin_cos_degrees, exact in its range reduction.
};

/// frames x joints x 3 world positions of every joint of every frame, one contiguous buffer.
[[nodiscard]] std::vector<double> forward_kinematics_all(const Motion& motion);

}  // namespace keypose
