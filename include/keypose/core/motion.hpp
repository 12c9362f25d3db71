// A whole motion in memory: the skeleton and a frames x channels block of values.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "keypose/core/frame_source.hpp"
#include "keypose/core/skeleton.hpp"

namespace keypose {

struct Motion {
  Skeleton skeleton;
  MotionHeader header;
  std::vector<double> values;  ///< frame_count() x skeleton.channel_count(), row-major.
  Warnings warnings;

  [[nodiscard]] std::size_t frame_count() const {
    const std::size_t c = skeleton.channel_count();
    return c == 0 ? zero_channel_frames : values.size() / c;
  }
  [[nodiscard]] std::span<const double> frame(std::size_t index) const {
    const std::size_t c = skeleton.channel_count();
    return std::span<const double>(values).subspan(index * c, c);
  }

  std::size_t zero_channel_frames = 0;  ///< Frame count when the skeleton has no channels.
};

/// Drains a source into memory.
[[nodiscard]] Result<Motion> read_all_frames(FrameSource& source);

}  // namespace keypose
