#include "keypose/evaluation/f_measure.hpp"

namespace keypose {

PrecisionRecall precision_recall(std::size_t extracted, std::size_t truths, std::size_t matched) {
  PrecisionRecall r;
  r.extracted = extracted;
  r.truths = truths;
  r.matched = matched;
  r.precision = extracted > 0 ? static_cast<double>(matched) / static_cast<double>(extracted) : 0.0;
  r.recall = truths > 0 ? static_cast<double>(matched) / static_cast<double>(truths) : 0.0;
  const double sum = r.precision + r.recall;
  r.f_measure = sum > 0 ? 2 * r.precision * r.recall / sum : 0.0;
  return r;
}

KeyposeScore score_keyposes(std::span<const double> extracted, std::span<const double> truth,
                            const ToleranceOptions& options) {
  KeyposeScore s;
  s.tolerance_frames = match_tolerances(truth, options);
  s.pairs = match_keyposes(extracted, truth, s.tolerance_frames);
  s.counts = precision_recall(extracted.size(), truth.size(), s.pairs.size());
  return s;
}

}  // namespace keypose
