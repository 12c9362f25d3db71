#include "keypose/core/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "keypose/core/sin_cos_degrees.hpp"

namespace keypose {

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton) {
  std::vector<int> all(skeleton.joint_count());
  std::iota(all.begin(), all.end(), 0);
  compile(skeleton, all);
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton, std::span<const int> points) {
  compile(skeleton, points);
}

void ForwardKinematics::compile(const Skeleton& skeleton, std::span<const int> points) {
  const std::size_t n = skeleton.joint_count();
  angle_to_radians_ = skeleton.angle_to_radians;
  angles_in_degrees_ = skeleton.angle_to_radians == degrees_to_radians;
  outputs_.assign(points.begin(), points.end());
  axis_rotation_.assign(n, Mat3::identity());
  world_position_.assign(n, Vec3{});

  // A joint's position needs the rotations of its strict ancestors only.
  std::vector<char> need_position(n, 0);
  std::vector<char> need_rotation(n, 0);
  for (int p : points) {
    need_position[p] = 1;
    for (int a = skeleton.joints[p].parent; a >= 0; a = skeleton.joints[a].parent) {
      need_position[a] = 1;
      need_rotation[a] = 1;
    }
  }

  steps_.clear();
  channel_refs_.clear();
  for (std::size_t j = 0; j < n; ++j) {
    if (!need_position[j]) continue;
    const Joint& joint = skeleton.joints[j];
    const Joint* parent = joint.parent >= 0 ? &skeleton.joints[joint.parent] : nullptr;
    Step step;
    step.joint = static_cast<int>(j);
    step.parent = joint.parent;
    step.need_rotation = need_rotation[j] != 0;
    step.replace_positions = skeleton.position_mode == PositionChannelMode::replace;
    step.translate_in_axis_frame = joint.translate_in_axis_frame;
    if (joint.axis_frame) step.axis_frame = *joint.axis_frame;
    if (parent && parent->axis_frame) {
      step.parent_has_axis_frame = true;
      step.parent_axis_inverse = parent->axis_frame->transposed();
    }
    if (step.parent_has_axis_frame || joint.axis_frame) {
      step.has_prefix = true;
      step.prefix = step.parent_axis_inverse * step.axis_frame;
    }
    std::vector<ChannelRef> positions, rotations;
    for (int c = 0; c < joint.channel_count; ++c) {
      const int index = joint.first_channel + c;
      const ChannelKind kind = skeleton.channels[index];
      if (kind == ChannelKind::ignored) continue;
      (is_position(kind) ? positions : rotations).push_back({index, channel_axis(kind)});
    }
    if (joint.composition == RotationComposition::extrinsic) std::reverse(rotations.begin(), rotations.end());
    step.first_position = static_cast<int>(channel_refs_.size());
    step.position_count = static_cast<int>(positions.size());
    channel_refs_.insert(channel_refs_.end(), positions.begin(), positions.end());
    step.first_rotation = static_cast<int>(channel_refs_.size());
    step.rotation_count = static_cast<int>(rotations.size());
    channel_refs_.insert(channel_refs_.end(), rotations.begin(), rotations.end());
    step.offset = joint.offset;
    if (positions.empty() && step.parent_has_axis_frame) step.offset = step.parent_axis_inverse * joint.offset;
    steps_.push_back(step);
  }
}

void ForwardKinematics::compute(std::span<const double> frame, std::span<double> out) {
  static const Mat3 identity = Mat3::identity();
  const ChannelRef* const refs = channel_refs_.data();
  for (const Step& step : steps_) {
    Vec3 local = step.offset;
    if (step.position_count > 0) {
      const ChannelRef* const positions = refs + step.first_position;
      if (step.translate_in_axis_frame) {
        // Acclaim translation dofs move the bone in its axis frame.
        double t[3] = {0, 0, 0};
        for (int k = 0; k < step.position_count; ++k) t[static_cast<int>(positions[k].axis)] = frame[positions[k].value_index];
        local = local + step.axis_frame * Vec3{t[0], t[1], t[2]};
      } else {
        double* component[3] = {&local.x, &local.y, &local.z};
        for (int k = 0; k < step.position_count; ++k) {
          double& target = *component[static_cast<int>(positions[k].axis)];
          const double v = frame[positions[k].value_index];
          target = step.replace_positions ? v : target + v;
        }
      }
      if (step.parent_has_axis_frame) local = step.parent_axis_inverse * local;
    }
    const Mat3& parent_rotation = step.parent >= 0 ? axis_rotation_[step.parent] : identity;
    const Vec3 parent_position = step.parent >= 0 ? world_position_[step.parent] : Vec3{};
    world_position_[step.joint] = parent_position + parent_rotation * local;
    if (step.need_rotation) {
      Mat3 rotation = step.has_prefix ? parent_rotation * step.prefix : parent_rotation;
      const ChannelRef* const rotations = refs + step.first_rotation;
      for (int k = 0; k < step.rotation_count; ++k) {
        const double angle = frame[rotations[k].value_index];
        double s, c;
        if (angles_in_degrees_) {
          sin_cos_degrees(angle, s, c);
        } else {
          s = std::sin(angle * angle_to_radians_);
          c = std::cos(angle * angle_to_radians_);
        }
        multiply_by_axis_rotation(rotation, rotations[k].axis, c, s);
      }
      axis_rotation_[step.joint] = rotation;
    }
  }
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const Vec3 p = world_position_[outputs_[i]];
    out[3 * i] = p.x;
    out[3 * i + 1] = p.y;
    out[3 * i + 2] = p.z;
  }
}

std::vector<double> forward_kinematics_all(const Motion& motion) {
  ForwardKinematics fk(motion.skeleton);
  const std::size_t stride = 3 * fk.point_count();
  std::vector<double> positions(motion.frame_count() * stride);
  std::vector<double> empty_frame;
  for (std::size_t f = 0; f < motion.frame_count(); ++f) {
    const std::span<const double> frame =
        motion.skeleton.channel_count() == 0 ? std::span<const double>(empty_frame) : motion.frame(f);
    fk.compute(frame, std::span<double>(positions).subspan(f * stride, stride));
  }
  return positions;
}

}  // namespace keypose
