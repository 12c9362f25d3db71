#include "keypose/evaluation/labelling_motion.hpp"

#include <algorithm>
#include <optional>

#include "keypose/core/forward_kinematics.hpp"
#include "keypose/core/rest_pose.hpp"

namespace keypose {

namespace {

int lowest_common_ancestor(const Skeleton& s, int a, int b) {
  for (int j = a; j >= 0; j = s.joints[j].parent) {
    if (s.is_ancestor_or_self(j, b)) return j;
  }
  return 0;
}

}  // namespace

std::string track_name(std::size_t track) {
  if (track < body_point_count) return std::string(body_point_name(body_point_at(track)));
  switch (static_cast<Track>(track)) {
    case Track::pelvis: return "pelvis";
    case Track::left_hip: return "left_hip";
    case Track::right_hip: return "right_hip";
  }
  return "?";
}

Result<LabellingMotion> load_labelling_motion(const std::string& path, const MotionOpenOptions& options) {
  LabellingMotion out;
  Result<std::unique_ptr<FrameSource>> opened = open_motion(path, options, out.warnings);
  if (!opened) return std::move(opened).error();
  FrameSource& source = **opened;
  out.header = source.header();
  const Skeleton& skeleton = source.skeleton();

  Result<BodyPointMapping> mapping = map_body_points(skeleton, {}, MissingPointPolicy::substitute, path, out.warnings);
  if (!mapping) return std::move(mapping).error();
  std::vector<int> joints;
  for (const MappedPoint& p : mapping->points) joints.push_back(p.joint);
  const int left_knee = joints[track_index(BodyPoint::left_knee)];
  const int right_knee = joints[track_index(BodyPoint::right_knee)];
  joints.push_back(lowest_common_ancestor(skeleton, left_knee, right_knee));
  joints.push_back(std::max(0, skeleton.joints[left_knee].parent));
  joints.push_back(std::max(0, skeleton.joints[right_knee].parent));

  ForwardKinematics fk(skeleton, joints);
  std::vector<double> values(skeleton.channel_count());
  std::vector<double> world(3 * track_count);
  std::vector<double> body_points;  // the first frames, for the rest-pose test
  for (;;) {
    Result<bool> more = source.read_frame(values);
    if (!more) return std::move(more).error();
    if (!*more) break;
    fk.compute(values, world);
    for (std::size_t t = 0; t < track_count; ++t) out.positions.push_back({world[3 * t], world[3 * t + 1], world[3 * t + 2]});
    if (out.frame_count <= rest_pose_window) body_points.insert(body_points.end(), world.begin(), world.begin() + 3 * body_point_count);
    ++out.frame_count;
  }
  for (Warning& w : source.take_warnings()) out.warnings.push_back(std::move(w));
  if (out.frame_count < 3) {
    return make_error(ErrorKind::bad_input, SourceLocation{path, 0, 0}, "fewer than 3 frames: nothing to label");
  }
  if (std::optional<std::string> reason = detect_leading_rest_pose(body_points, body_point_count)) {
    out.first_frame = 1;
    out.skip_reason = std::move(*reason);
  }

  std::vector<double> heights;
  for (std::size_t f = out.first_frame; f < out.frame_count; ++f) {
    const double floor = std::min(out.at(f, track_index(BodyPoint::left_ankle)).y,
                                  out.at(f, track_index(BodyPoint::right_ankle)).y);
    heights.push_back(out.at(f, track_index(BodyPoint::head)).y - floor);
  }
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  out.body_height = heights[heights.size() / 2];
  if (!(out.body_height > 0)) {
    return make_error(ErrorKind::bad_input, SourceLocation{path, 0, 0},
                      "the head is not above the ankles along +y: labelling rules need a y-up rig",
                      "CMU files are y-up; other rigs need converting first");
  }
  return out;
}

}  // namespace keypose
