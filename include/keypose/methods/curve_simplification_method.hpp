// Curve simplification (Lim & Thalmann 2001): the pose trajectory (see pose_trajectory.hpp) is
// simplified as a polyline is by Ramer-Douglas-Peucker. A segment between two keys is split at
// the pose farthest from its chord while that distance exceeds epsilon; every segment ends in a
// key at both sides, so the first and last kept frames are always keys.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "keypose/methods/chord_search.hpp"
#include "keypose/methods/keypose_method.hpp"
#include "keypose/methods/pose_trajectory.hpp"

namespace keypose {

/// Indices of the keys, ascending, the first and last pose included (a single key for a
/// single pose, none for none). A segment is split while its farthest pose is strictly farther
/// than `epsilon` (length); among equally far poses the earliest wins.
[[nodiscard]] std::vector<std::size_t> simplify_pose_curve(const PoseTrajectory& trajectory, double epsilon,
                                                           ChordDistance distance);

struct CurveSimplificationSettings {
  /// epsilon as a fraction of the motion's pose_spread (so it adapts to units and to how much
  /// the motion moves). Default: see docs/methods.md.
  double epsilon_fraction = 0.5;
  ChordDistance distance = ChordDistance::segment;
  /// Also report the first and last kept frames, which are keys whatever the motion does.
  bool report_ends = false;
  /// Instead of epsilon: stop at this many interior keys, splitting the segment with the largest
  /// error first (error_splits.hpp); fewer when the poses lie on the chords sooner.
  std::optional<std::size_t> count;
};

class CurveSimplificationMethod final : public KeyposeMethod {
 public:
  explicit CurveSimplificationMethod(CurveSimplificationSettings settings) : settings_(settings) {}
  /// Parameters: epsilon=FRACTION of the pose spread (default 0.5, >= 0), chord=segment|time
  /// (default segment), ends=true|false (default false), count=N (instead of epsilon).
  [[nodiscard]] static const MethodDeclaration& declaration();

  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::string label() const override;
  [[nodiscard]] nlohmann::ordered_json settings() const override;
  [[nodiscard]] bool needs_body_points() const override { return true; }
  [[nodiscard]] Result<std::vector<Keypose>> extract(const MotionAnalysis& analysis,
                                                     const MethodRequest& request) const override;

 private:
  CurveSimplificationSettings settings_;
};

}  // namespace keypose
