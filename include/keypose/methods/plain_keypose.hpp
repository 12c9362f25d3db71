// The keypose record of a method that picks frames rather than extrema.
#pragma once

#include <cmath>
#include <cstddef>

#include "keypose/core/keypose.hpp"
#include "keypose/core/motion_analysis.hpp"

namespace keypose {

/// Kind key, the raw GV at the frame (as every method reports), no prominence (NaN).
/// Precondition: frame < analysis.frame_count.
[[nodiscard]] inline Keypose plain_keypose(const MotionAnalysis& analysis, std::size_t frame) {
  Keypose k;
  k.frame = frame;
  k.time = analysis.time(frame);
  k.kind = KeyposeKind::key;
  k.gv = analysis.gv[frame];
  k.prominence = std::nan("");
  return k;
}

}  // namespace keypose
