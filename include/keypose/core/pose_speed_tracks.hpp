// The speed and size of the pose frame by frame, computed while the frames stream through the
// analysis pass, so that hold and stop detection (methods/holds.hpp, motion_stops.hpp) need no
// kept body points: 8 bytes per frame and smoothing instead of 384.
//
// The pose is that of methods/pose_trajectory.hpp (the body points relative to their
// centroid); the speed is methods/pose_speed.hpp's pose_speed(), bit for bit: each coordinate
// smoothed by gaussian_smooth (mirrored ends), central differences (one-sided at the ends),
// the root-mean-square over the points. The stream keeps only the poses the smoothing window
// needs (a ring of at least 2 radius + 2 poses).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace keypose {

/// The pose of `point_count` points (x y z each) relative to their centroid, as
/// pose_trajectory() computes it. `pose` has 3 point_count values.
void centroid_relative_pose(std::span<const double> points, std::size_t point_count, std::span<double> pose);

/// sqrt(sum of x^2 / count), the sum added in index order from 0: a pose's size (its centred
/// points' coordinates, count = the points: the root-mean-square distance from the centroid,
/// whose median over the poses is body_size()) or its speed (the coordinates' velocities).
[[nodiscard]] double root_mean_square(std::span<const double> values, std::size_t count);

/// root_mean_square() of rows of `dimension` values (as pose_speed() and body_size() add them
/// too), four rows at a time: four independent sums,
/// whose additions overlap instead of each waiting for the one before. Write a row at row(),
/// then add() it; results go to `out` in row order once four are in, or at flush().
class RootMeanSquares {
 public:
  RootMeanSquares(std::size_t dimension, std::size_t count)
      : dimension_(dimension), count_(count), rows_(4 * dimension) {}
  [[nodiscard]] double* row() { return rows_.data() + pending_ * dimension_; }
  void add(std::vector<double>& out);
  void flush(std::vector<double>& out);

 private:
  std::size_t dimension_, count_, pending_ = 0;
  std::vector<double> rows_;
};

/// The pose speed of a stream of poses, one smoothing.
class PoseSpeedStream {
 public:
  /// Preconditions: frame_time > 0; sigma_seconds >= 0 (0 = raw coordinates).
  PoseSpeedStream(std::size_t point_count, double frame_time, double sigma_seconds);

  /// The next centroid-relative pose (3 point_count values).
  void add(std::span<const double> pose);
  /// Room for the speeds of `poses` poses, so that the track does not move as it grows.
  void reserve(std::size_t poses) { speed_.reserve(poses); }
  /// The speed of every pose added (length / s), as pose_speed() gives it for the same poses.
  [[nodiscard]] std::vector<double> finish();

 private:
  [[nodiscard]] const double* raw(std::ptrdiff_t frame) const;
  /// Where smoothed pose `frame` is (one of the last smoothed_slots).
  [[nodiscard]] double* smoothed(std::ptrdiff_t frame);
  /// Smooths pose `frame` of `n` poses (n < 0: the end is not known yet, and the window does not reach it).
  void smooth(std::ptrdiff_t frame, std::ptrdiff_t n);
  /// Smooths poses `frame` and `frame` + 1, whose windows lie in the poses seen (frame >= radius).
  void smooth_pair(std::ptrdiff_t frame);
  /// The speed of pose `frame` from its smoothed neighbours, when `n` poses are known to exist.
  void speed_of(std::ptrdiff_t frame, std::ptrdiff_t n);

  std::size_t dimension_;
  std::size_t point_count_;
  double frame_time_;
  bool smoothed_;
  std::vector<double> kernel_;
  std::ptrdiff_t radius_ = 0;
  std::ptrdiff_t count_ = 0;
  std::ptrdiff_t ring_poses_;
  /// The last ring_poses_ (a power of 2) raw poses, pose f at f % ring_poses_ and again
  /// ring_poses_ later, so that a window of poses is rows in order from its first.
  std::vector<double> ring_;
  static constexpr std::ptrdiff_t smoothed_slots = 4;  ///< A pair and the pose before it, and the one before that.
  std::vector<double> smooth_;         ///< The last smoothed_slots smoothed poses, pose f at f % smoothed_slots.
  std::vector<const double*> window_;  ///< The raw poses under the kernel, for smooth().
  std::ptrdiff_t smoothed_count_ = 0;
  std::vector<double> speed_;
  RootMeanSquares speeds_;  ///< The velocities of the poses whose speeds are not in speed_ yet.
};

/// What the analysis pass keeps of the pose's motion (AnalysisOptions::keep.pose_speed_sigmas).
struct PoseSpeedTracks {
  std::size_t first_frame = 0;              ///< Analysis frame of entry 0 (analysis.first_frame).
  std::vector<double> sigmas_seconds;       ///< The smoothings kept, in increasing order.
  std::vector<std::vector<double>> speeds;  ///< The pose speed of frames first_frame.. per smoothing.
  double median_size = 0;                   ///< The median pose size (root_mean_square()) of frames first_frame..

  [[nodiscard]] bool empty() const { return sigmas_seconds.empty(); }
  /// The pose speed smoothed with `sigma_seconds`, or nullptr when not kept.
  [[nodiscard]] const std::vector<double>* speed(double sigma_seconds) const;
  /// The median pose size, as body_size() gives it; 0 when there are no poses.
  [[nodiscard]] double body_size() const { return median_size; }
};

/// Builds PoseSpeedTracks from the frames' body points as they come, from a first frame that
/// may be decided only after some frames (the rest-pose test): frames come in while it is not
/// known are held until start_at().
class PoseSpeedRecorder {
 public:
  PoseSpeedRecorder(std::vector<double> sigmas_seconds, std::size_t point_count, double frame_time);

  /// The GV's body points of the next frame (3 point_count values).
  void add(std::span<const double> points);
  /// Room for `frames` frames (a hint: more may come), so that the tracks do not move as they grow.
  void reserve(std::size_t frames);
  /// Poses start at frame `first_frame`; frames before it are dropped. Call once.
  void start_at(std::size_t first_frame);
  [[nodiscard]] bool started() const { return started_; }
  /// Precondition: started().
  [[nodiscard]] PoseSpeedTracks finish();

 private:
  void feed(std::span<const double> points);

  std::size_t point_count_;
  PoseSpeedTracks tracks_;
  std::vector<PoseSpeedStream> streams_;
  RootMeanSquares sizes_;           ///< The centred poses whose sizes are not in pose_sizes_ yet.
  std::vector<double> pose_sizes_;  ///< Every pose's size, for the median at finish().
  std::vector<double> held_;        ///< The points of frames that came before start_at().
  std::size_t frames_ = 0;
  bool started_ = false;
};

}  // namespace keypose
