// The rules every analysed frame follows, whatever its source: a file's frames through forward
// kinematics (analyze_motion, core/motion_analysis.hpp) or body points computed elsewhere
// (analyze_points, core/point_analysis.hpp). Frames come a block at a time as columns of
// coordinates; the GV, the tracks, the pose speeds and the posture sample are kept as asked.
// When the frames end, finish() decides the first analysed frame (the range, skip_frames or
// the leading rest pose) and what the whole motion gets: warnings (a range past the end, too
// few frames, a GV that is the same in every frame, points in a plane in some frames) and
// refusals (a range or skip that leaves no frame, points in a plane in every frame, a GV that
// is not finite, a body that is not a person unless allowed).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "keypose/core/motion_analysis.hpp"

namespace keypose {

class FrameAnalysis {
 public:
  /// The most frames add() takes at once.
  static constexpr std::size_t block_frames = 32;

  /// `out` holds the motion's header, skeleton, mapping, points (those of the GV) and its
  /// warnings so far; `landmarks` are the columns that follow the points (the pelvis and hips
  /// found). `out` must outlive this.
  FrameAnalysis(MotionAnalysis& out, const AnalysisOptions& options, std::vector<BodyTrack> landmarks);

  /// Room for `frames` frames (a header's count: a hint, capped), so that the kept tracks are
  /// not moved as they grow.
  void reserve(std::size_t frames);
  /// Room for `frames` frames of the kept tracks too: from an estimate bounded by the file's
  /// size (FrameSource::frames_left_estimate), not a header's word, as they are large.
  void reserve_tracks(std::size_t frames);
  /// How many frames to read next (at most block_frames): fewer near options.end, 0 past it.
  [[nodiscard]] std::size_t wanted() const;
  /// The next `frames` frames: columns[3 c + a][f] is coordinate a of column c (the points,
  /// then the landmarks) in frame f. Without points (an unmapped rig, read to inspect it) the
  /// GV is NaN. A frame from checked_from() on whose GV is not a finite number is refused.
  [[nodiscard]] Status add(std::span<const double* const> columns, std::size_t frames);
  /// The first frame whose values are checked: frames the settings skip (start, skip_frames)
  /// are not analysed, so a damaged value there is no error.
  [[nodiscard]] std::size_t checked_from() const { return checked_from_; }
  /// After the last frame: the first analysed frame, the warnings, the pose speeds, the up
  /// and the body check, in `out`; or why the motion cannot be analysed.
  [[nodiscard]] Status finish();
  /// Whether the rest-pose test found one in frame 0 (after finish(), or once its window is in).
  [[nodiscard]] bool rest_pose_found() const { return rest_pose_ && rest_pose_->has_value(); }

 private:
  void test_rest_pose();
  [[nodiscard]] std::size_t first_analysed();
  [[nodiscard]] Status check_gv();
  [[nodiscard]] Status check_body();

  MotionAnalysis& out_;
  const AnalysisOptions& options_;
  std::vector<BodyTrack> landmarks_;
  std::size_t point_values_ = 0;  ///< 3 x the GV's points.
  std::size_t track_values_ = 0;  ///< What the tracks keep of a row: the points, and the landmarks when asked.
  std::size_t row_values_ = 0;    ///< The points and the landmarks.
  bool keep_tracks_ = false;
  bool keep_speeds_ = false;
  bool first_given_ = false;  ///< The first analysed frame is given (start, skip_frames, keep every frame).
  std::size_t start_ = 0;
  std::size_t checked_from_ = 0;
  PostureSample sample_;
  PoseSpeedRecorder speeds_;
  std::vector<double> gv_;    ///< One block's GV.
  std::vector<double> row_;   ///< One frame's points and landmarks.
  std::vector<double> head_;  ///< The first frames' points, for the rest-pose test.
  /// The rest-pose test's answer, once its window of frames is in (or the frames have ended).
  std::optional<std::optional<std::string>> rest_pose_;
};

}  // namespace keypose
