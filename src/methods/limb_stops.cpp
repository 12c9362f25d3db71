#include "keypose/methods/limb_stops.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "keypose/core/extrema.hpp"
#include "keypose/core/smoothing.hpp"
#include "keypose/methods/noise_level.hpp"
#include "keypose/methods/pose_speed.hpp"

namespace keypose {

std::span<const BodyPoint> stopping_limbs() {
  static constexpr BodyPoint limbs[] = {BodyPoint::left_wrist, BodyPoint::right_wrist, BodyPoint::left_ankle,
                                        BodyPoint::right_ankle};
  return limbs;
}

std::vector<double> limb_speed(const PoseTrajectory& t, std::size_t point_index, double frame_time,
                               double sigma_seconds) {
  const std::size_t n = t.pose_count, d = t.dimension();
  std::vector<double> speed(n, 0.0);
  if (n < 2 || point_index >= t.point_count) return speed;
  std::vector<double> column(n);
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t f = 0; f < n; ++f) column[f] = t.coordinates[f * d + 3 * point_index + a];
    const std::vector<double> smooth =
        sigma_seconds > 0 ? gaussian_smooth(column, smoothing_sigma_frames(sigma_seconds, frame_time)) : column;
    for (std::size_t f = 0; f < n; ++f) {
      const std::size_t lo = f == 0 ? 0 : f - 1, hi = f + 1 == n ? f : f + 1;
      const double v = (smooth[hi] - smooth[lo]) / (static_cast<double>(hi - lo) * frame_time);
      speed[f] += v * v;
    }
  }
  for (double& s : speed) s = std::sqrt(s);
  return speed;
}

std::vector<LimbStop> find_limb_stops(const PoseTrajectory& t, std::span<const BodyPoint> points, double frame_time,
                                      const LimbStopSettings& s) {
  std::vector<LimbStop> out;
  const std::size_t n = t.pose_count;
  const double sigma = smoothing_sigma_frames(s.sigma_seconds, frame_time);  // samples
  const auto edge = static_cast<std::size_t>(std::ceil(3.0 * sigma));
  if (n <= 2 * edge + 2) return out;
  const std::size_t lo = edge, hi = n - edge;  // reliable poses [lo, hi)
  const double floor = std::max(1e-9 * body_size(t) / frame_time, DBL_MIN);
  auto ln = [floor](double v) { return std::log(std::max(v, floor)); };
  for (BodyPoint limb : stopping_limbs()) {
    const auto it = std::find(points.begin(), points.end(), limb);
    if (it == points.end()) continue;
    const auto j = static_cast<std::size_t>(it - points.begin());
    const std::vector<double> smooth = limb_speed(t, j, frame_time, s.sigma_seconds);
    const std::vector<double> raw = limb_speed(t, j, frame_time, 0.0);
    std::vector<double> log_speed(n), residual;
    std::transform(smooth.begin(), smooth.end(), log_speed.begin(), ln);
    for (std::size_t i = lo; i < hi; ++i) residual.push_back(ln(raw[i]) - log_speed[i]);
    const double min_prominence = s.noise_factor * robust_sigma(residual) * gaussian_noise_gain(sigma);
    const std::vector<Extremum> minima = find_local_extrema(log_speed, ExtremaSelection::minima);
    const std::vector<double> prominence_of = prominences(log_speed, minima);
    for (std::size_t k = 0; k < minima.size(); ++k) {
      const Extremum& e = minima[k];
      if (e.index < lo || e.index >= hi) continue;
      const double p = prominence_of[k];
      if (p >= min_prominence) out.push_back({e.index, limb, smooth[e.index], p});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const LimbStop& a, const LimbStop& b) { return a.index < b.index; });
  return out;
}

}  // namespace keypose
