// Salient poses (Roberts, Lewis, Anjyo, Seo and Cheung 2019, "Optimal and interactive keyframe
// selection for motion capture"): the k keys that minimise the largest distance of any pose
// from the time-linear interpolation between its two neighbouring keys, found exactly by
// dynamic programming when its tables fit a memory budget, and otherwise (long takes) by an
// approximation with a certified bound on how far it can be from the optimum.
//
// The first and last kept frames are fixed keys: interpolation needs them, and they are keys
// whatever the motion does. The method places k further (interior) keys and by default reports
// only those, so a request for k keyposes yields exactly k (as uniform sampling does), and the
// evaluation is not handed two keyposes the criterion never chose. ends=true reports k + 2.
//
// Poses and distances are those of pose_trajectory.hpp (centroid-relative body points, RMS
// point distance). The error of pose i between keys a < i < b is
//   e(a, b, i) = ||p_i - p_a - t (p_b - p_a)||,  t = (i - a) / (b - a),
// and with the Gram matrix G = [<p_i, p_j>] its square is
//   G_ii + (1-t)^2 G_aa + t^2 G_bb - 2 (1-t) G_ia - 2 t G_ib + 2 t (1-t) G_ab,
// O(1) per term, so all segment errors cost O(n W^2 / 2) for n poses and segments of at most W
// frames, instead of O(n W^2 d). Segments that cannot be part of an optimal selection are cut
// short (see SalientOptions::prune), which leaves the result unchanged.
//
// The exact DP needs the Gram band (8 n W bytes) and its tables (12 n k bytes): quadratic in
// the take's length without max_segment. Above SalientOptions::exact_budget_bytes (64 MiB,
// about 2,900 frames; every take of the paper's evaluation is below it) the selection is
// approximated in O(n d) memory: a greedy cover (salient_poses_method.cpp) gives an upper bound
// U, a set of disjoint windows a certified lower bound LB <= optimum, and the result says both
// (SalientSelection::exact, lower_bound), so the caller can say how far from the optimum it is.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "keypose/methods/keypose_method.hpp"
#include "keypose/methods/pose_trajectory.hpp"

namespace keypose {

/// Squared interpolation errors of a trajectory, from its Gram matrix. The poses are first
/// centred on the mean pose: that changes no error (the interpolation weights sum to 1) and
/// keeps the inner products small, so the expansion loses few digits to cancellation.
class InterpolationErrors {
 public:
  /// Keeps <p_i, p_j> for |i - j| <= max_segment, where 0 (or anything from pose_count - 1
  /// up) keeps them all: 8 * pose_count * (max_segment() + 1) bytes.
  InterpolationErrors(const PoseTrajectory& trajectory, std::size_t max_segment);

  [[nodiscard]] std::size_t pose_count() const { return n_; }
  [[nodiscard]] std::size_t point_count() const { return points_; }
  [[nodiscard]] std::size_t max_segment() const { return width_; }

  /// e(a, b, i)^2, summed over the 3J coordinates (length^2), from the Gram expansion.
  /// Preconditions: a < b, a <= i <= b, b - a <= max_segment(), b < pose_count().
  [[nodiscard]] double squared(std::size_t a, std::size_t b, std::size_t i) const;

  /// The squared segment error max_{a<i<b} e(a, b, i)^2 (0 when b = a + 1) of every segment
  /// ending at b and at most max_segment() long: out[b - 1 - a] for a = b - 1 down to
  /// b - out.size(). A segment whose error exceeds `cap` is cut short and reported as
  /// +infinity; every other value is exact and the same whatever the cap.
  /// Precondition: out.size() <= min(b, max_segment()).
  void segment_errors_ending_at(std::size_t b, std::span<double> out, double cap) const;

 private:
  [[nodiscard]] double gram(std::size_t i, std::size_t j) const {  // i <= j <= i + width_
    return gram_[i * (width_ + 1) + (j - i)];
  }
  std::size_t n_ = 0;
  std::size_t points_ = 0;
  std::size_t width_ = 0;
  std::vector<double> gram_;      ///< n x (width + 1): row i holds <p_i, p_(i+d)> for d = 0..width.
  std::vector<double> diagonal_;  ///< <p_i, p_i>, contiguous for the inner loop.
};

/// When select_salient_poses() and fewest_salient_poses() solve exactly.
enum class SalientExactness {
  automatic,  ///< Exact when the DP's tables fit SalientOptions::exact_budget_bytes, else approximate.
  always,     ///< Exact, or refused when the tables would need more than 240 MB.
  never,      ///< Always approximate (for comparisons and tests).
};

struct SalientOptions {
  /// Longest segment between neighbouring keys, in frames; 0 = no limit. A limit bounds time
  /// (O(n W^2)) and memory (O(n W)) and makes the result optimal among selections that obey it.
  std::size_t max_segment = 0;
  /// Skip the rest of a segment once one of its poses is known to be farther from the chord
  /// than the error of a feasible selection (greedy splitting, even spacing, the optimum with
  /// short segments). Exact: such a segment is in no optimal selection. false only for tests
  /// that check exactly that.
  bool prune = true;
  SalientExactness exactness = SalientExactness::automatic;
  /// automatic: the largest Gram band plus DP tables solved exactly, bytes.
  double exact_budget_bytes = 64.0 * 1024 * 1024;
};

struct SalientSelection {
  std::vector<std::size_t> keys;  ///< The k interior keys, ascending trajectory indices (0 and n-1 are the fixed ends).
  double max_error = 0;  ///< The minimised objective: largest e(a, b, i) / sqrt(J) (RMS point distance, length).
  double squared_objective = 0;  ///< The same before the root: largest e(a, b, i)^2 summed over coordinates.
  /// True when keys are the optimum. False when approximated: then max_error is the selection's
  /// own (evaluated exactly), and no selection of as many keys does better than lower_bound.
  bool exact = true;
  /// Count mode: no k interior keys keep every pose within less than this (RMS point distance);
  /// max_error when exact. Error mode: unused (0).
  double lower_bound = 0;
  /// Error mode: no fewer interior keys than this can keep every pose within the bound
  /// (keys.size() when exact and the bound is met).
  std::size_t fewest_possible = 0;
  double exact_bytes = 0;  ///< What the exact DP's tables need (or needed), bytes.
};

/// The optimal selection of k interior keys; among equal optima the one whose keys are earliest
/// (lexicographically, from the last key back). Fails (bad usage) when k > pose_count - 2, or
/// when no selection can keep every segment within max_segment. Above the memory budget
/// (SalientOptions::exactness) the selection is approximated (exact = false, lower_bound set);
/// exactness = always refuses instead when the tables would need more than 240 MB.
[[nodiscard]] Result<SalientSelection> select_salient_poses(const PoseTrajectory& trajectory, std::size_t k,
                                                            const SalientOptions& options = {});

/// The fewest interior keys (k >= 1, and as many as max_segment needs) whose optimal selection
/// keeps every pose within `max_error` (RMS point distance, length) of the interpolation; the
/// selection for that k. When no k up to pose_count - 2 does, the selection with the most keys.
/// Fails as select_salient_poses does (too few frames, memory). Approximated above the budget:
/// then a greedy cover whose every segment is within max_error, and fewest_possible says how
/// many keys any selection within max_error needs at least.
[[nodiscard]] Result<SalientSelection> fewest_salient_poses(const PoseTrajectory& trajectory, double max_error,
                                                            const SalientOptions& options = {});

struct SalientPosesSettings {
  std::optional<std::size_t> count;  ///< k; nullopt = error_fraction, else MethodRequest::keypose_count.
  /// When set (and count is not): k is the fewest keys keeping every pose within this fraction
  /// of the pose spread (pose_trajectory.hpp) of the interpolation, fewest_salient_poses().
  std::optional<double> error_fraction;
  double max_segment_seconds = 0;  ///< 0 = no limit.
  bool report_ends = false;        ///< Also report the two fixed end keys.
  SalientExactness exactness = SalientExactness::automatic;
};

class SalientPosesMethod final : public KeyposeMethod {
 public:
  explicit SalientPosesMethod(SalientPosesSettings settings) : settings_(settings) {}
  /// Parameters: count=K (>= 1), or error=FRACTION (> 0; the fewest keys within FRACTION x pose
  /// spread), or neither (k = MethodRequest::keypose_count, which is then required; count and
  /// error together are a usage error); max_segment=SECONDS (default 0 = no limit),
  /// ends=true|false (default false), exact=auto|always|never (default auto: exact within
  /// the memory budget, else approximate and say so through MethodRequest::notes).
  [[nodiscard]] static const MethodDeclaration& declaration();

  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::string label() const override;
  [[nodiscard]] nlohmann::ordered_json settings() const override;
  [[nodiscard]] bool needs_body_points() const override { return true; }
  [[nodiscard]] Result<std::vector<Keypose>> extract(const MotionAnalysis& analysis,
                                                     const MethodRequest& request) const override;

 private:
  SalientPosesSettings settings_;
};

}  // namespace keypose
