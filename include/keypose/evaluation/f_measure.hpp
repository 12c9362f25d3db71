// Precision, recall and F-measure of one trial's keyposes against its ground truth.
//
// P = matched / extracted, R = matched / truths, F = 2PR / (P + R) (the paper's F_measure).
// Undefined cases, our convention: no extracted keyposes gives P = 0; no truths gives R = 0;
// P + R = 0 gives F = 0. So a method that finds nothing scores 0, never NaN, and enters the
// category means as a failure rather than disappearing from them.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "keypose/evaluation/keypose_matching.hpp"
#include "keypose/evaluation/match_tolerance.hpp"

namespace keypose {

struct PrecisionRecall {
  std::size_t extracted = 0;
  std::size_t truths = 0;
  std::size_t matched = 0;
  double precision = 0;
  double recall = 0;
  double f_measure = 0;
};

/// From the counts, with the conventions above.
[[nodiscard]] PrecisionRecall precision_recall(std::size_t extracted, std::size_t truths, std::size_t matched);

/// Everything about one trial's score: the tolerances used and the pairs found.
struct KeyposeScore {
  PrecisionRecall counts;
  std::vector<double> tolerance_frames;  ///< Per truth, as match_tolerances() gave it.
  std::vector<MatchedPair> pairs;
};

/// Matches `extracted` to `truth` (both in frames, increasing) one-to-one under `options`
/// and counts. The frames must share one frame rate.
[[nodiscard]] KeyposeScore score_keyposes(std::span<const double> extracted, std::span<const double> truth,
                                          const ToleranceOptions& options);

}  // namespace keypose
