// The JSON report of one motion's keyposes, shared by single-file and batch extraction
// (README "Output format").
#pragma once

#include <span>

#include "input_options.hpp"
#include "keypose/core/keypose.hpp"
#include "keypose/io/analysis_json.hpp"
#include "keypose/methods/keypose_method.hpp"

namespace keypose::cli {

/// analysis_json() plus "settings" (the method's and the input options') and "keyposes".
[[nodiscard]] Json extraction_report(const MotionAnalysis& analysis, const KeyposeMethod& method,
                                     const InputOptions& input, std::span<const Keypose> keyposes);

}  // namespace keypose::cli
