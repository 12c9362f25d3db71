#include "keypose/core/forward_kinematics.hpp"

#include <algorithm>
#include <numeric>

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
  outputs_.assign(points.begin(), points.end());
  world_rotation_.assign(n, Mat3::identity());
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
  for (std::size_t j = 0; j < n; ++j) {
    if (!need_position[j]) continue;
    const Joint& joint = skeleton.joints[j];
    Step step;
    step.joint = static_cast<int>(j);
    step.parent = joint.parent;
    step.need_rotation = need_rotation[j] != 0;
    step.replace_positions = skeleton.position_mode == PositionChannelMode::replace;
    step.offset = joint.offset;
    for (int c = 0; c < joint.channel_count; ++c) {
      const int index = joint.first_channel + c;
      const ChannelKind kind = skeleton.channels[index];
      if (kind == ChannelKind::ignored) continue;
      ChannelRef ref{index, channel_axis(kind)};
      if (is_position(kind)) {
        step.positions.push_back(ref);
      } else {
        step.rotations.push_back(ref);
      }
    }
    if (joint.composition == RotationComposition::extrinsic) {
      std::reverse(step.rotations.begin(), step.rotations.end());
    }
    if (joint.axis_frame) {
      step.has_axis_frame = true;
      step.axis_frame = *joint.axis_frame;
      step.axis_frame_inverse = joint.axis_frame->transposed();
      step.translate_in_axis_frame = joint.translate_in_axis_frame;
    }
    steps_.push_back(std::move(step));
  }
}

void ForwardKinematics::compute(std::span<const double> frame, std::span<double> out) {
  static const Mat3 identity = Mat3::identity();
  for (const Step& step : steps_) {
    Vec3 local = step.offset;
    if (!step.positions.empty()) {
      double* component[3] = {&local.x, &local.y, &local.z};
      if (step.translate_in_axis_frame) {
        // Acclaim translation dofs move the bone in its axis frame.
        Vec3 t;
        double* t_component[3] = {&t.x, &t.y, &t.z};
        for (const ChannelRef& ref : step.positions) {
          *t_component[static_cast<int>(ref.axis)] = frame[ref.value_index];
        }
        local = local + step.axis_frame * t;
      } else {
        for (const ChannelRef& ref : step.positions) {
          double& target = *component[static_cast<int>(ref.axis)];
          target = step.replace_positions ? frame[ref.value_index] : target + frame[ref.value_index];
        }
      }
    }
    const Mat3& parent_rotation = step.parent >= 0 ? world_rotation_[step.parent] : identity;
    const Vec3 parent_position = step.parent >= 0 ? world_position_[step.parent] : Vec3{};
    world_position_[step.joint] = parent_position + parent_rotation * local;
    if (step.need_rotation) {
      Mat3 rotation = step.has_axis_frame ? parent_rotation * step.axis_frame : parent_rotation;
      for (const ChannelRef& ref : step.rotations) {
        multiply_by_axis_rotation(rotation, ref.axis, frame[ref.value_index] * angle_to_radians_);
      }
      if (step.has_axis_frame) rotation = rotation * step.axis_frame_inverse;
      world_rotation_[step.joint] = rotation;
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
