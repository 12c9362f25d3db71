#include "keypose/methods/gv_stops_method.hpp"

#include <algorithm>
#include <cmath>

#include "keypose/methods/method_parameters.hpp"
#include "keypose/methods/plain_keypose.hpp"
#include "keypose/methods/pose_trajectory.hpp"

namespace keypose {

Result<std::unique_ptr<KeyposeMethod>> GvStopsMethod::create(const MethodParameters& p) {
  const std::string name = "gv-stops";
  if (Status st = check_parameters(name, p, {"smooth", "prominence", "still", "dip"}); !st) return std::move(st).error();
  GvStopsSettings s;
  Result<double> smooth = number_parameter(name, p, "smooth", s.smoothing_sigma_seconds, 0);
  if (!smooth) return std::move(smooth).error();
  if (*smooth <= 0) {
    return usage_error("gv-stops: smooth must be > 0 seconds",
                       "the pose speed needs smoothed body points; the holds and the merging are measured in sigmas");
  }
  s.smoothing_sigma_seconds = *smooth;
  Result<double> prominence = number_parameter(name, p, "prominence", s.min_prominence, 0);
  if (!prominence) return std::move(prominence).error();
  s.min_prominence = *prominence;
  Result<double> still = number_parameter(name, p, "still", s.still_body_sizes_per_second, 0);
  if (!still) return std::move(still).error();
  s.still_body_sizes_per_second = *still;
  Result<double> dip = number_parameter(name, p, "dip", s.dip_noise_factor, 0);
  if (!dip) return std::move(dip).error();
  s.dip_noise_factor = *dip;
  return std::unique_ptr<KeyposeMethod>(new GvStopsMethod(s));
}

nlohmann::ordered_json GvStopsMethod::settings() const {
  nlohmann::ordered_json j;
  j["method"] = "gv-stops";
  j["mode"] = "max";
  j["smoothing_sigma_s"] = settings_.smoothing_sigma_seconds;
  j["min_prominence_ln_gv"] = settings_.min_prominence;
  j["still_body_sizes_per_s"] = settings_.still_body_sizes_per_second;
  j["dip_noise_factor"] = settings_.dip_noise_factor;
  j["merge_window_s"] = gaussian_fwhm(settings_.smoothing_sigma_seconds);
  return j;
}

Result<std::vector<Keypose>> GvStopsMethod::extract(const MotionAnalysis& analysis, const MethodRequest&) const {
  Result<PoseTrajectory> trajectory = pose_trajectory(analysis, "gv-stops");
  if (!trajectory) return std::move(trajectory).error();
  const double frame_time = analysis.header.frame_time;
  const std::vector<Keypose> maxima =
      extract_gv_keyposes(analysis.gv, analysis.first_frame, frame_time, settings_.gv());
  const MotionStops stops = find_motion_stops(*trajectory, frame_time, settings_.stops());

  // Every event as a candidate keypose; a stop ranks by how slow the pose is there.
  struct Event {
    Keypose keypose;
    double speed;  // NaN for GV maxima
  };
  std::vector<Event> events;
  // Inside a hold the pose does not change: what GV does there is sway, and the hold is
  // represented by its boundaries.
  for (const Keypose& k : maxima) {
    if (!stops.in_hold(k.frame - trajectory->first_frame)) events.push_back({k, std::nan("")});
  }
  for (const MotionStop& s : stops.stops) {
    events.push_back({plain_keypose(analysis, trajectory->first_frame + s.index), s.speed});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.keypose.frame < b.keypose.frame; });

  // Greedy clusters: the events within the merge window after a cluster's first event.
  const auto window = static_cast<std::size_t>(std::lround(gaussian_fwhm(settings_.smoothing_sigma_seconds) / frame_time));
  auto better = [](const Event& a, const Event& b) {  // is a the better representative?
    const bool a_gv = std::isnan(a.speed), b_gv = std::isnan(b.speed);
    if (a_gv != b_gv) return a_gv;
    return a_gv ? a.keypose.prominence > b.keypose.prominence : a.speed < b.speed;
  };
  std::vector<Keypose> out;
  for (std::size_t i = 0; i < events.size();) {
    std::size_t best = i, j = i + 1;
    while (j < events.size() && events[j].keypose.frame - events[i].keypose.frame <= window) {
      if (better(events[j], events[best])) best = j;
      ++j;
    }
    out.push_back(events[best].keypose);
    i = j;
  }
  return out;
}

}  // namespace keypose
