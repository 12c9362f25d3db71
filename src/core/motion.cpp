#include "keypose/core/motion.hpp"

namespace keypose {

Result<Motion> read_all_frames(FrameSource& source) {
  Motion motion;
  motion.skeleton = source.skeleton();
  motion.header = source.header();
  const std::size_t channels = motion.skeleton.channel_count();
  std::vector<double> frame(channels);
  for (;;) {
    Result<bool> more = source.read_frame(frame);
    if (!more) return std::move(more).error();
    if (!more.value()) break;
    if (channels == 0) {
      ++motion.zero_channel_frames;
    } else {
      motion.values.insert(motion.values.end(), frame.begin(), frame.end());
    }
  }
  motion.warnings = source.take_warnings();
  return motion;
}

}  // namespace keypose
