#include "keypose/core/motion_analysis.hpp"

#include <algorithm>

#include "keypose/core/forward_kinematics.hpp"
#include "keypose/core/generalized_variance.hpp"
#include "keypose/core/rest_pose.hpp"

namespace keypose {

Result<MotionAnalysis> analyze_motion(FrameSource& source, const AnalysisOptions& options, Warnings warnings) {
  MotionAnalysis out;
  out.header = source.header();
  out.skeleton = source.skeleton();
  out.warnings = std::move(warnings);

  Result<BodyPointMapping> mapping =
      map_body_points(out.skeleton, options.mapping, options.missing_points, out.header.file, out.warnings);
  if (!mapping) return std::move(mapping).error();
  out.mapping = std::move(mapping).value();
  out.points = out.mapping.present();
  const std::vector<int> joints = out.mapping.joints();

  ForwardKinematics fk(out.skeleton, joints);
  const std::size_t stride = 3 * joints.size();
  std::vector<double> values(out.skeleton.channel_count());
  std::vector<double> points(stride);
  std::vector<double> head;  // the first frames, for the rest-pose test
  for (;;) {
    Result<bool> more = source.read_frame(values);
    if (!more) return std::move(more).error();
    if (!more.value()) break;
    fk.compute(values, points);
    out.gv.push_back(generalized_variance(points));
    if (options.keep_body_points) out.body_points.insert(out.body_points.end(), points.begin(), points.end());
    if (out.frame_count <= rest_pose_window) head.insert(head.end(), points.begin(), points.end());
    ++out.frame_count;
  }
  for (Warning& w : source.take_warnings()) out.warnings.push_back(std::move(w));

  if (options.skip_frames) {
    out.first_frame = std::min(*options.skip_frames, out.frame_count);
    if (out.first_frame > 0) out.skip_reason = "--skip-frames " + std::to_string(*options.skip_frames);
  } else if (options.detect_rest_pose) {
    if (std::optional<std::string> reason = detect_leading_rest_pose(head, joints.size())) {
      out.first_frame = 1;
      out.skip_reason = std::move(*reason);
    }
  }
  if (out.frame_count - out.first_frame < 3) {
    out.warnings.push_back({SourceLocation{out.header.file, 0, 0},
                            "fewer than 3 frames to analyse: a curve this short has no interior extrema"});
  }
  return out;
}

}  // namespace keypose
