#include "ground_truth_check.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace keypose::cli {

/// Checks the ground truth against the motion; fails on frames the motion does not have.
Status check_truth(const GroundTruth& truth, const MotionAnalysis& analysis, Warnings& warnings) {
  const SourceLocation where{truth.file, 0, 0};
  for (const GroundTruthKeypose& k : truth.keyposes) {
    if (k.frame >= analysis.frame_count) {
      return make_error(ErrorKind::bad_input, where,
                        fmt::format("ground-truth frame {} is past the motion's last frame {}", k.frame,
                                    analysis.frame_count - 1),
                        "is this the ground truth of " + analysis.header.file + "?");
    }
  }
  const std::string truth_name = std::filesystem::path(truth.motion_file).filename().string();
  if (truth_name != std::filesystem::path(analysis.header.file).filename().string()) {
    warnings.push_back({where, "this ground truth is for " + truth_name + ", the motion is " + analysis.header.file});
  }
  if (std::abs(truth.fps - analysis.header.fps()) > 1e-6 * truth.fps) {
    warnings.push_back({where, fmt::format("the ground truth is labelled at {:g} fps but the motion is read at {:g} fps; "
                                           "pass --fps {:g}",
                                           truth.fps, analysis.header.fps(), truth.fps)});
  }
  return {};
}

}  // namespace keypose::cli
