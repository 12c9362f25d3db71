// The stick-figure poses of chosen frames: the 16 body points and the hips (the joints the
// knees hang from), which the GV analysis does not keep.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "input_options.hpp"
#include "keypose/core/motion_analysis.hpp"
#include "keypose/render/stick_figure.hpp"

namespace keypose::cli {

/// Re-reads `path` with the same options that produced `analysis` and computes, by forward
/// kinematics, the figure joints of `frames` (strictly increasing file frame indices, each below
/// analysis.frame_count). World coordinates in the file's length unit. Dropped body points
/// stay unknown. Errors are the reader's (the file changed since it was analysed).
[[nodiscard]] Result<std::vector<StickFigurePose>> read_figure_poses(const std::string& path, const InputOptions& options,
                                                                     const MotionAnalysis& analysis,
                                                                     std::span<const std::size_t> frames);

}  // namespace keypose::cli
