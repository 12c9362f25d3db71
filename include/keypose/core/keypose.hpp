// A keypose: one representative frame of a motion, as any method reports it.
#pragma once

#include <cmath>
#include <cstddef>
#include <string_view>

#include "keypose/core/extrema.hpp"

namespace keypose {

/// Extrema-based methods say which extremum; the others report plain keys.
enum class KeyposeKind { minimum, maximum, key };

[[nodiscard]] constexpr std::string_view to_string(KeyposeKind kind) {
  return kind == KeyposeKind::minimum ? "min" : (kind == KeyposeKind::maximum ? "max" : "key");
}
[[nodiscard]] constexpr KeyposeKind keypose_kind(ExtremumKind kind) {
  return kind == ExtremumKind::minimum ? KeyposeKind::minimum : KeyposeKind::maximum;
}

struct Keypose {
  std::size_t frame = 0;  ///< 0-based index into the file's frames (a leading T-pose counts).
  double time = 0;        ///< frame * frame_time, seconds.
  KeyposeKind kind = KeyposeKind::maximum;
  double gv = 0;          ///< Raw GV at the frame (file length units ^ 6), whatever the method.
  /// Prominence of the extremum in the log of the method's signal (ln GV for the GV methods);
  /// NaN for methods that do not pick extrema.
  double prominence = std::nan("");
};

}  // namespace keypose
