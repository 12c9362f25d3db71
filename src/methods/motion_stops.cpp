#include "keypose/methods/motion_stops.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "keypose/core/extrema.hpp"
#include "keypose/methods/noise_level.hpp"
#include "keypose/methods/pose_speed.hpp"

namespace keypose {

bool MotionStops::in_hold(std::size_t index) const {
  return std::any_of(holds.begin(), holds.end(), [index](const auto& h) { return h.first <= index && index <= h.second; });
}

double gaussian_fwhm(double sigma) { return 2.0 * std::sqrt(2.0 * std::log(2.0)) * sigma; }

MotionStops find_motion_stops(const PoseTrajectory& t, double frame_time, const StopSettings& s) {
  MotionStops out;
  const std::size_t n = t.pose_count;
  const double sigma = s.sigma_seconds / frame_time;  // samples
  out.speed = pose_speed(t, frame_time, s.sigma_seconds);
  out.body_size = body_size(t);
  out.still_speed = s.still_body_sizes_per_second * out.body_size;
  out.hold_min_poses = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(gaussian_fwhm(sigma))));
  out.edge_poses = static_cast<std::size_t>(std::ceil(3.0 * sigma));
  if (n <= 2 * out.edge_poses + 2) return out;  // nothing but edges
  const std::size_t lo = out.edge_poses, hi = n - out.edge_poses;  // reliable poses [lo, hi)

  // ln speed, floored so that a pose that does not move at all gives a finite number.
  const double floor = std::max(1e-9 * out.body_size / frame_time, DBL_MIN);
  auto ln = [floor](double v) { return std::log(std::max(v, floor)); };
  std::vector<double> log_speed(n);
  std::transform(out.speed.begin(), out.speed.end(), log_speed.begin(), ln);
  const std::vector<double> raw = pose_speed(t, frame_time, 0.0);
  std::vector<double> residual;
  for (std::size_t i = lo; i < hi; ++i) residual.push_back(ln(raw[i]) - log_speed[i]);
  out.noise = robust_sigma(residual) * gaussian_noise_gain(sigma);
  out.min_dip_prominence = s.noise_factor * out.noise;

  // Holds: runs of still poses with at least hold_min_poses of them in the reliable range.
  for (std::size_t a = 0; a < n;) {
    if (!(out.speed[a] < out.still_speed)) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && out.speed[b + 1] < out.still_speed) ++b;
    const std::size_t reliable_from = std::max(a, lo), reliable_to = std::min(b + 1, hi);
    if (reliable_to > reliable_from && reliable_to - reliable_from >= out.hold_min_poses) {
      out.holds.emplace_back(a, b);
      if (a > lo) out.stops.push_back({a, StopKind::hold_start, out.speed[a], 0});
      if (b + 1 < hi) out.stops.push_back({b, StopKind::hold_end, out.speed[b], 0});
    }
    a = b + 1;
  }
  for (const Extremum& e : find_local_extrema(log_speed, ExtremaSelection::minima)) {
    if (e.index < lo || e.index >= hi || out.in_hold(e.index)) continue;
    const double p = prominence(log_speed, e);
    if (p >= out.min_dip_prominence) out.stops.push_back({e.index, StopKind::dip, out.speed[e.index], p});
  }
  std::sort(out.stops.begin(), out.stops.end(),
            [](const MotionStop& x, const MotionStop& y) { return x.index < y.index; });
  return out;
}

}  // namespace keypose
