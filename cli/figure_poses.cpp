#include "figure_poses.hpp"

#include "keypose/core/forward_kinematics.hpp"

namespace keypose::cli {

Result<std::vector<StickFigurePose>> read_figure_poses(const std::string& path, const InputOptions& options,
                                                       const MotionAnalysis& analysis,
                                                       std::span<const std::size_t> frames) {
  Warnings ignored;  // printed when the analysis read the file
  Result<std::unique_ptr<FrameSource>> source = open_motion(path, motion_open_options(options), ignored);
  if (!source) return std::move(source).error();
  const Skeleton& skeleton = (*source)->skeleton();

  // FK outputs, and which figure joint each one is.
  std::vector<int> joints;
  std::vector<FigureJoint> targets;
  for (const MappedPoint& p : analysis.mapping.points) {
    if (p.joint < 0) continue;
    joints.push_back(p.joint);
    targets.push_back(figure_joint(p.target));
  }
  const std::pair<BodyPoint, FigureJoint> hips[] = {{BodyPoint::left_knee, FigureJoint::left_hip},
                                                     {BodyPoint::right_knee, FigureJoint::right_hip}};
  for (const auto& [knee, hip] : hips) {
    const int knee_joint = analysis.mapping.points[static_cast<std::size_t>(knee)].joint;
    if (knee_joint < 0 || static_cast<std::size_t>(knee_joint) >= skeleton.joint_count()) continue;
    if (const int parent = skeleton.joints[static_cast<std::size_t>(knee_joint)].parent; parent >= 0) {
      joints.push_back(parent);
      targets.push_back(hip);
    }
  }
  ForwardKinematics fk(skeleton, joints);
  std::vector<double> values(skeleton.channel_count());
  std::vector<double> positions(3 * fk.point_count());
  std::vector<StickFigurePose> poses;
  poses.reserve(frames.size());
  for (std::size_t frame = 0; poses.size() < frames.size(); ++frame) {
    Result<bool> more = (*source)->read_frame(values);
    if (!more) return std::move(more).error();
    if (!*more) {
      return make_error(ErrorKind::bad_input, SourceLocation{path, 0, 0},
                        "the file ended before frame " + std::to_string(frames[poses.size()]),
                        "was it changed while keypose was reading it?");
    }
    if (frame != frames[poses.size()]) continue;
    fk.compute(values, positions);
    StickFigurePose pose;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      pose.set(targets[i], {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]});
    }
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace keypose::cli
