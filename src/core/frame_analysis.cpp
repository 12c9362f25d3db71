#include "keypose/core/frame_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "keypose/core/generalized_variance.hpp"
#include "keypose/core/rest_pose.hpp"
#include "keypose/core/setting_names.hpp"

namespace keypose {

namespace {

std::string frames_text(std::size_t count) { return std::to_string(count) + (count == 1 ? " frame" : " frames"); }

/// Where a refusal of the body points at: the declaration of its neck (the spine's top), else
/// of the root, else the motion.
SourceLocation body_location(const MotionAnalysis& a) {
  const int neck = a.mapping.points[static_cast<std::size_t>(BodyPoint::neck)].joint;
  const int joint = neck >= 0 ? neck : 0;
  SourceLocation where =
      a.skeleton.joints.empty() ? SourceLocation{} : a.skeleton.joints[static_cast<std::size_t>(joint)].declared_at;
  if (where.file.empty()) where = SourceLocation{a.header.file, 0, 0};
  return where;
}

std::vector<BodyTrack> sample_columns(const MotionAnalysis& out, const std::vector<BodyTrack>& landmarks) {
  std::vector<BodyTrack> columns;
  for (BodyPoint p : out.points) columns.push_back(body_track(p));
  columns.insert(columns.end(), landmarks.begin(), landmarks.end());
  return columns;
}

}  // namespace

FrameAnalysis::FrameAnalysis(MotionAnalysis& out, const AnalysisOptions& options, std::vector<BodyTrack> landmarks)
    : out_(out),
      options_(options),
      landmarks_(std::move(landmarks)),
      sample_(sample_columns(out, landmarks_)),
      speeds_(options.keep.pose_speed_sigmas, out.points.size(), out.header.frame_time),
      gv_(block_frames, std::nan("")) {
  const KeptData& keep = options.keep;
  out_.range_start = options.start;
  out_.range_end = options.end;
  point_values_ = 3 * out.points.size();
  row_values_ = point_values_ + 3 * landmarks_.size();
  track_values_ = point_values_ + (keep.landmarks ? 3 * landmarks_.size() : 0);
  keep_tracks_ = keep.body_points || keep.landmarks;
  if (keep_tracks_) {
    out_.tracks =
        BodyTracks(out.points, keep.landmarks ? std::span<const BodyTrack>(landmarks_) : std::span<const BodyTrack>());
  }
  keep_speeds_ = !keep.pose_speed_sigmas.empty();
  start_ = options.start.value_or(0);
  checked_from_ = std::max(start_, options.skip_frames.value_or(0));
  first_given_ = options.start || options.skip_frames || !options.detect_rest_pose;
  row_.resize(row_values_);
  if (keep_speeds_ && first_given_) speeds_.start_at(first_analysed());
}

namespace {
constexpr std::size_t most_reserved = std::size_t{1} << 22;  // 9.7 hours at 120 fps; reserved memory is not touched
}  // namespace

void FrameAnalysis::reserve(std::size_t frames) {
  frames = std::min(frames, most_reserved);
  out_.gv.reserve(frames);
  if (keep_speeds_) speeds_.reserve(frames);
}

void FrameAnalysis::reserve_tracks(std::size_t frames) {
  frames = std::min(frames, most_reserved);
  reserve(frames);
  if (keep_tracks_) out_.tracks.reserve(frames * track_values_);
}

std::size_t FrameAnalysis::wanted() const {
  if (!options_.end) return block_frames;
  if (out_.frame_count > *options_.end) return 0;
  return std::min(block_frames, *options_.end + 1 - out_.frame_count);
}

void FrameAnalysis::test_rest_pose() {
  if (!rest_pose_) rest_pose_ = detect_leading_rest_pose(head_, out_.points.size());
}

std::size_t FrameAnalysis::first_analysed() {
  if (options_.start) return start_;
  if (options_.skip_frames) return *options_.skip_frames;
  if (!options_.detect_rest_pose) return 0;
  test_rest_pose();
  return rest_pose_->has_value() ? 1 : 0;
}

Status FrameAnalysis::add(std::span<const double* const> columns, std::size_t frames) {
  if (point_values_ > 0) {
    generalized_variance_columns(columns.first(point_values_), frames, gv_.data());
    for (std::size_t f = 0; f < frames; ++f) {
      if (std::isfinite(gv_[f]) || out_.frame_count + f < checked_from_) continue;
      std::vector<double> points(point_values_);
      for (std::size_t j = 0; j < point_values_; ++j) points[j] = columns[j][f];
      return non_finite_gv_error(SourceLocation{out_.header.file, 0, 0}, out_.frame_count + f, points);
    }
  }
  out_.gv.insert(out_.gv.end(), gv_.begin(), gv_.begin() + static_cast<std::ptrdiff_t>(frames));
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t frame = out_.frame_count;
    const bool in_head = frame <= rest_pose_window;
    const bool sampled = frame >= start_ && point_values_ > 0 && sample_.wants(frame);
    if (keep_tracks_ || keep_speeds_ || in_head || sampled) {
      for (std::size_t j = 0; j < row_values_; ++j) row_[j] = columns[j][f];
      const std::span<const double> points = std::span<const double>(row_).first(point_values_);
      if (keep_tracks_) out_.tracks.append(std::span<const double>(row_).first(track_values_));
      if (in_head) head_.insert(head_.end(), points.begin(), points.end());
      if (sampled) sample_.offer(frame, row_);
      if (keep_speeds_) {
        speeds_.add(points);
        if (frame == rest_pose_window && !speeds_.started()) speeds_.start_at(first_analysed());
      }
    }
    ++out_.frame_count;
  }
  return {};
}

Status FrameAnalysis::finish() {
  MotionAnalysis& out = out_;
  const SourceLocation file{out.header.file, 0, 0};
  const std::string last = out.frame_count > 0 ? std::to_string(out.frame_count - 1) : "-";
  test_rest_pose();
  if (options_.start) {
    if (start_ >= out.frame_count) {
      return make_error(ErrorKind::bad_usage, file,
                        spelled("start", std::to_string(start_)) + " is past the end: the motion has " +
                            frames_text(out.frame_count) + " (0.." + last + ")",
                        "frame numbers count from 0; give a start below " + std::to_string(out.frame_count));
    }
    out.first_frame = start_;
    if (start_ > 0) {
      out.skip_reason = "before " + spelled("start", std::to_string(start_));
      out.first_frame_setting = "start";
    }
  } else if (options_.skip_frames) {
    const std::size_t skip = *options_.skip_frames;
    if (skip >= out.frame_count) {
      return make_error(ErrorKind::bad_usage, file,
                        spelled("skip_frames", std::to_string(skip)) + " skips every frame: the motion has " +
                            frames_text(out.frame_count),
                        "skip fewer frames than that (or leave " + spelled("skip_frames") + " out to detect a T-pose)");
    }
    out.first_frame = skip;
    if (skip > 0) {
      out.skip_reason = spelled("skip_frames", std::to_string(skip));
      out.first_frame_setting = "skip_frames";
    }
  } else if (options_.detect_rest_pose && *rest_pose_) {
    out.first_frame = 1;
    out.skip_reason = **rest_pose_;
  }
  if (options_.end && *options_.end >= out.frame_count) {
    out.warnings.push_back({file, spelled("end", std::to_string(*options_.end)) + " is past the end: the motion has " +
                                      frames_text(out.frame_count) + "; analysing up to frame " + last});
  }
  if (keep_speeds_) {
    if (!speeds_.started()) speeds_.start_at(out.first_frame);
    out.pose_speeds = speeds_.finish();
  }
  if (Status st = check_gv(); !st) return st;

  // Which way is up, and whether this is a person, from the analysed frames.
  sample_.drop_before(out.first_frame);
  out.up = estimate_up(sample_);
  out.posture = std::move(sample_);
  if (out.points.empty()) return {};
  out.body_check = check_biped(out.posture, out.up);
  return check_body();
}

Status FrameAnalysis::check_gv() {
  MotionAnalysis& out = out_;
  const SourceLocation file{out.header.file, 0, 0};
  const std::string last = out.frame_count > 0 ? std::to_string(out.frame_count - 1) : "-";
  if (out.frame_count - out.first_frame < 3) {
    out.warnings.push_back({file, "fewer than 3 frames to analyse: a curve this short has no interior extrema"});
  }
  if (out.points.empty() || out.frame_count == out.first_frame) return {};
  const auto first = out.gv.begin() + static_cast<std::ptrdiff_t>(out.first_frame);
  // GV = 0: the points span no volume (a flat rig, 2-D keypoints padded with z = 0); ln GV has
  // no value there. (A GV that is not finite was refused as its frame came, by add().)
  const std::size_t flat =
      static_cast<std::size_t>(std::count_if(first, out.gv.end(), [](double g) { return g <= 0; }));
  const std::size_t analysed = out.frame_count - out.first_frame;
  std::optional<Error> refusal;
  if (flat == analysed) {
    refusal = make_error(ErrorKind::bad_input, file,
                         "the body points lie in a plane in every analysed frame (GV = 0): 2-D data?",
                         "the GV is the volume the 16 points span; 2-D keypoints padded with z = 0, or a flat rig, "
                         "span none: give 3-D positions");
  }
  if (refusal) {
    if (!options_.inspect_only) return *refusal;
    out.warnings.push_back({file, refusal->message});
    return {};
  }
  if (flat > 0) {
    const auto at = std::find_if(first, out.gv.end(), [](double g) { return g <= 0; });
    out.warnings.push_back({file, "the body points lie in a plane (GV = 0) in " + frames_text(flat) +
                                      ", the first frame " + std::to_string(at - out.gv.begin()) +
                                      ": ln GV has no value there"});
  } else if (analysed >= 3) {
    const auto [low, high] = std::minmax_element(first, out.gv.end());
    if (*high - *low <= 1e-12 * std::abs(*high)) {
      out.warnings.push_back({file, "GV is the same in every analysed frame (" + std::to_string(out.first_frame) +
                                        ".." + last +
                                        "): the pose does not change (or the body moves only as a rigid whole), "
                                        "so the curve has no extremum and there are no keyposes"});
    }
  }
  return {};
}

Status FrameAnalysis::check_body() {
  MotionAnalysis& out = out_;
  if (out.body_check.upright_biped || options_.inspect_only) return {};
  if (out.body_check.refuse && options_.refuse_non_biped) {
    return make_error(ErrorKind::bad_input, body_location(out),
                      "this body, seen with " + out.up.axis + " up, is " + out.body_check.summary,
                      "keypose finds the keyposes of people; to analyse this body anyway pass " +
                          spelled_on("allow_non_biped") + " (it is recorded in the settings)");
  }
  out.warnings.push_back({SourceLocation{out.header.file, 0, 0},
                          "the body is " + out.body_check.summary +
                              (out.body_check.refuse ? "; analysed as asked (" + spelled_on("allow_non_biped") + ")"
                                                     : "; the up direction and the pictures may be off")});
  return {};
}

}  // namespace keypose
