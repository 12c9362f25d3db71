#include "keypose/core/motion_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "keypose/core/block_kinematics.hpp"
#include "keypose/core/frame_analysis.hpp"
#include "keypose/core/setting_names.hpp"

namespace keypose {

namespace {

/// The landmark columns (pelvis, hips) and their joints.
void add_landmarks(const Skeleton& skeleton, const BodyPointMapping& mapping, std::vector<BodyTrack>& tracks,
                   std::vector<int>& joints) {
  const LandmarkJoints found = find_landmark_joints(skeleton, mapping);
  const std::pair<BodyTrack, std::optional<int>> landmarks[] = {{BodyTrack::pelvis, found.pelvis},
                                                                {BodyTrack::left_hip, found.left_hip},
                                                                {BodyTrack::right_hip, found.right_hip}};
  for (const auto& [track, joint] : landmarks) {
    if (!joint) continue;
    tracks.push_back(track);
    joints.push_back(*joint);
  }
}

bool is_finite(double v) { return std::isfinite(v); }

/// A joint whose position is not a finite number (the viewer draws every joint).
Error non_finite_joint_error(const MotionAnalysis& a, std::size_t frame, std::span<const double> joints) {
  std::size_t j = 0;
  while (j + 1 < joints.size() / 3 && std::isfinite(joints[3 * j]) && std::isfinite(joints[3 * j + 1]) &&
         std::isfinite(joints[3 * j + 2])) {
    ++j;
  }
  const std::string name = j < a.skeleton.joints.size() ? a.skeleton.joints[j].name : std::to_string(j);
  return make_error(ErrorKind::bad_input, SourceLocation{a.header.file, 0, 0},
                    "the position of joint '" + name + "' in frame " + std::to_string(frame) +
                        " is not a finite number: a value of the frame overflows",
                    "a value of this frame (a root position, an offset) is damaged or far too large; fix or cut the "
                    "frame (" +
                        spelled("start") + ", " + spelled("end") + ")");
}

}  // namespace

UpDirection motion_up(const MotionAnalysis& analysis) {
  if (analysis.up.decided || analysis.tracks.empty()) return analysis.up;
  return estimate_up(analysis.tracks, analysis.first_frame);
}

Result<MotionAnalysis> analyze_motion(FrameSource& source, const AnalysisOptions& options, Warnings warnings) {
  MotionAnalysis out;
  out.header = source.header();
  out.skeleton = source.skeleton();
  out.warnings = std::move(warnings);

  Warnings mapping_warnings;
  Result<BodyPointMapping> mapping =
      map_body_points(out.skeleton, options.mapping, options.missing_points, out.header.file, mapping_warnings);
  if (mapping) {
    out.mapping = std::move(mapping).value();
    out.warnings.insert(out.warnings.end(), mapping_warnings.begin(), mapping_warnings.end());
  } else if (options.inspect_only) {  // what was found is shown; the failed attempt's warnings would be noise
    out.mapping_problem = std::move(mapping).error();
    out.mapping = map_body_points_partially(out.skeleton, options.mapping, out.header.file);
  } else {
    return std::move(mapping).error();
  }
  if (!out.mapping_problem) out.points = out.mapping.present();

  // What FK computes, in column order: the GV's points, then the landmarks (the pelvis and
  // the hips, ancestors of the knees, so FK passes them anyway); the frames' rules are
  // FrameAnalysis's (what is kept of them, the first analysed frame, the motion's checks).
  const KeptData& keep = options.keep;
  std::vector<int> track_joints = out.mapping_problem ? std::vector<int>() : out.mapping.joints();
  std::vector<BodyTrack> landmarks;
  if (!out.points.empty()) add_landmarks(out.skeleton, out.mapping, landmarks, track_joints);
  FrameAnalysis frames(out, options, landmarks);
  if (out.header.declared_frames) frames.reserve(*out.header.declared_frames);

  // One FK pass per block of frames, in structure-of-arrays form (block_kinematics.hpp).
  // Without every joint, FK computes just the columns' joints, in column order, so that its
  // output is the GV's points followed by the landmarks; with every joint, the columns are
  // gathered from the joints.
  BlockForwardKinematics fk =
      keep.joints ? BlockForwardKinematics(out.skeleton) : BlockForwardKinematics(out.skeleton, track_joints);
  static_assert(BlockForwardKinematics::block_frames == FrameAnalysis::block_frames);
  constexpr std::size_t block = BlockForwardKinematics::block_frames;
  const std::size_t channels = out.skeleton.channel_count();
  std::vector<double> values(block * channels);
  std::vector<const double*> columns(3 * track_joints.size());
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const std::size_t output = keep.joints ? static_cast<std::size_t>(track_joints[j / 3]) : j / 3;
    columns[j] = fk.coordinate(output, static_cast<int>(j % 3));
  }
  std::vector<double> joints(3 * fk.point_count());
  // The joints that may be missing in a frame (a marker file's markers) are not held to being finite.
  const std::size_t checked_joint_values = std::min(joints.size(), 3 * source.always_present_joints());
  for (;;) {
    const std::size_t wanted = frames.wanted();
    if (wanted == 0) break;
    Result<std::size_t> got = source.read_frames(values, wanted);
    if (!got) return std::move(got).error();
    const std::size_t read = got.value();
    if (read == 0) break;
    fk.compute(values, read);
    const std::size_t block_start = out.frame_count;
    if (block_start == 0 && read == wanted) {  // room for the rest, as the first block's size tells
      if (const std::optional<std::size_t> left = source.frames_left_estimate())
        frames.reserve_tracks(read + *left + *left / 32);
    }
    if (Status st = frames.add(columns, read); !st) return std::move(st).error();
    for (std::size_t f = 0; f < read; ++f) {
      if (keep.joints) {
        for (std::size_t i = 0; i < fk.point_count(); ++i) fk.point(f, i, joints.data() + 3 * i);
        if (block_start + f >= frames.checked_from() &&
            !std::all_of(joints.begin(), joints.begin() + static_cast<std::ptrdiff_t>(checked_joint_values),
                         is_finite)) {
          return non_finite_joint_error(out, block_start + f, joints);
        }
        out.joint_positions.insert(out.joint_positions.end(), joints.begin(), joints.end());
      }
      if (keep.channel_values) {
        const auto first = values.begin() + static_cast<std::ptrdiff_t>(f * channels);
        out.channel_values.insert(out.channel_values.end(), first, first + static_cast<std::ptrdiff_t>(channels));
      }
    }
    if (read < wanted) break;
  }
  for (Warning& w : source.take_warnings()) out.warnings.push_back(std::move(w));
  if (Status st = frames.finish(); !st) return std::move(st).error();
  refine_cmu_bvh_convention(out.mapping, frames.rest_pose_found());
  return out;
}

}  // namespace keypose
