#include "keypose/core/posture_sample.hpp"

#include <algorithm>

namespace keypose {

PostureSample::PostureSample(std::span<const BodyTrack> columns, std::size_t capacity)
    : columns_(columns.begin(), columns.end()),
      stride_(3 * columns.size()),
      capacity_(std::max<std::size_t>(capacity, 2)) {
  column_.fill(-1);
  for (std::size_t c = 0; c < columns_.size(); ++c) column_[track_index(columns_[c])] = static_cast<int>(c);
  // Room for a full sample at once: growing would touch about twice its pages.
  frames_.reserve(capacity_);
  positions_.reserve(capacity_ * stride_);
}

PostureSample PostureSample::of_tracks(const BodyTracks& tracks, std::size_t first_frame, std::size_t capacity) {
  PostureSample sample(tracks.columns(), capacity);
  for (std::size_t f = first_frame; f < tracks.frame_count(); ++f) sample.offer(f, tracks.frame(f));
  return sample;
}

void PostureSample::offer(std::size_t frame, std::span<const double> row) {
  if (!started_) {
    origin_ = frame;
    started_ = true;
  }
  if ((frame - origin_) % spacing_ != 0) return;
  if (frames_.size() == capacity_) {
    // Keep samples 0, 2, 4, ...: the spacing doubles and stays even from the origin.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < frames_.size(); i += 2, ++kept) {
      frames_[kept] = frames_[i];
      std::copy_n(positions_.begin() + static_cast<std::ptrdiff_t>(i * stride_), stride_,
                  positions_.begin() + static_cast<std::ptrdiff_t>(kept * stride_));
    }
    frames_.resize(kept);
    positions_.resize(kept * stride_);
    spacing_ *= 2;
    if ((frame - origin_) % spacing_ != 0) return;
  }
  frames_.push_back(frame);
  positions_.insert(positions_.end(), row.begin(), row.begin() + static_cast<std::ptrdiff_t>(stride_));
}

void PostureSample::drop_before(std::size_t frame) {
  std::size_t first = 0;
  while (first < frames_.size() && frames_[first] < frame) ++first;
  frames_.erase(frames_.begin(), frames_.begin() + static_cast<std::ptrdiff_t>(first));
  positions_.erase(positions_.begin(), positions_.begin() + static_cast<std::ptrdiff_t>(first * stride_));
}

}  // namespace keypose
