// From a stream of frames to the paper's signal: body points and GV per frame, with the
// leading rest pose found. Streams: memory grows with the frame count only by what is kept
// (8 bytes of GV per frame, plus 384 bytes of body points when asked for).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "keypose/core/body_points.hpp"
#include "keypose/core/frame_source.hpp"

namespace keypose {

struct AnalysisOptions {
  MissingPointPolicy missing_points = MissingPointPolicy::substitute;
  std::vector<MappingOverride> mapping;     ///< From a mapping file; empty = automatic only.
  std::optional<std::size_t> skip_frames;   ///< Skip exactly this many leading frames (no detection).
  bool detect_rest_pose = true;             ///< false keeps every frame.
  bool keep_body_points = true;             ///< Keep frames x points x 3 (for --points, pictures, other methods).
};

struct MotionAnalysis {
  MotionHeader header;
  Skeleton skeleton;
  BodyPointMapping mapping;
  std::vector<BodyPoint> points;  ///< The points in the GV (16 unless some were dropped).
  std::size_t frame_count = 0;
  std::size_t first_frame = 0;    ///< Frames [0, first_frame) are skipped for keyposes.
  std::string skip_reason;        ///< Why they were skipped; empty when none were.
  std::vector<double> body_points;///< frame_count x points.size() x 3, world, when kept.
  std::vector<double> gv;         ///< GV of every frame, skipped ones included.
  Warnings warnings;

  [[nodiscard]] std::size_t point_count() const { return points.size(); }
  [[nodiscard]] double time(std::size_t frame) const { return static_cast<double>(frame) * header.frame_time; }
  [[nodiscard]] std::span<const double> frame_points(std::size_t frame) const {
    const std::size_t stride = 3 * points.size();
    return std::span<const double>(body_points).subspan(frame * stride, stride);
  }
};

/// Reads every frame of `source`. `warnings` (from opening, such as ASF warnings) come first
/// in the result's warnings.
[[nodiscard]] Result<MotionAnalysis> analyze_motion(FrameSource& source, const AnalysisOptions& options,
                                                    Warnings warnings = {});

}  // namespace keypose
