#include "keypose/methods/sequential_clustering_method.hpp"

#include "keypose/methods/method_parameters.hpp"
#include "keypose/methods/plain_keypose.hpp"

namespace keypose {

std::vector<std::size_t> sequential_cluster_keys(const PoseTrajectory& trajectory, double delta) {
  std::vector<std::size_t> keys;
  if (trajectory.pose_count == 0) return keys;
  keys.push_back(0);
  for (std::size_t i = 1; i < trajectory.pose_count; ++i) {
    if (pose_distance(trajectory.pose(i), trajectory.pose(keys.back()), trajectory.point_count) > delta) {
      keys.push_back(i);
    }
  }
  return keys;
}

Result<std::unique_ptr<KeyposeMethod>> SequentialClusteringMethod::create(const MethodParameters& p) {
  const std::string name = "cluster";
  if (Status st = check_parameters(name, p, {"delta", "ends"}); !st) return std::move(st).error();
  SequentialClusteringSettings s;
  Result<double> delta = number_parameter(name, p, "delta", s.delta_fraction, 0);
  if (!delta) return std::move(delta).error();
  Result<bool> ends = flag_parameter(name, p, "ends", s.report_first);
  if (!ends) return std::move(ends).error();
  s.delta_fraction = *delta;
  s.report_first = *ends;
  return std::unique_ptr<KeyposeMethod>(new SequentialClusteringMethod(s));
}

std::string SequentialClusteringMethod::label() const {
  return "Clustering delta=" + short_number(settings_.delta_fraction);
}

nlohmann::ordered_json SequentialClusteringMethod::settings() const {
  nlohmann::ordered_json j;
  j["method"] = "cluster";
  j["delta_fraction_of_pose_spread"] = settings_.delta_fraction;
  j["report_ends"] = settings_.report_first;
  j["key"] = "first frame of each cluster";
  j["pose"] = "16 body points relative to their centroid; RMS point distance";
  return j;
}

Result<std::vector<Keypose>> SequentialClusteringMethod::extract(const MotionAnalysis& analysis,
                                                                 const MethodRequest&) const {
  Result<PoseTrajectory> trajectory = pose_trajectory(analysis, "cluster");
  if (!trajectory) return std::move(trajectory).error();
  const double delta = settings_.delta_fraction * pose_spread(*trajectory);
  std::vector<Keypose> out;
  for (std::size_t key : sequential_cluster_keys(*trajectory, delta)) {
    if (key == 0 && !settings_.report_first) continue;
    out.push_back(plain_keypose(analysis, trajectory->first_frame + key));
  }
  return out;
}

}  // namespace keypose
