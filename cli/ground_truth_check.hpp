// Checks that a ground-truth file belongs to the motion it is drawn over.
#pragma once

#include "keypose/core/motion_analysis.hpp"
#include "keypose/evaluation/ground_truth.hpp"

namespace keypose::cli {

/// Fails on truth frames the motion does not have; warns when the file names or the frame
/// rates differ.
[[nodiscard]] Status check_truth(const GroundTruth& truth, const MotionAnalysis& analysis, Warnings& warnings);

}  // namespace keypose::cli
