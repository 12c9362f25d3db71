#include "keypose/methods/curve_simplification_method.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "keypose/methods/error_splits.hpp"
#include "keypose/methods/method_table.hpp"
#include "keypose/methods/plain_keypose.hpp"

namespace keypose {

std::vector<std::size_t> simplify_pose_curve(const PoseTrajectory& trajectory, double epsilon, ChordDistance distance) {
  const std::size_t n = trajectory.pose_count;
  if (n == 0) return {};
  std::vector<bool> is_key(n, false);
  is_key.front() = is_key.back() = true;
  const ChordSearch search(trajectory);
  // An explicit stack instead of recursion: a trajectory can be split thousands of times deep.
  std::vector<std::pair<std::size_t, std::size_t>> pending = {{0, n - 1}};
  while (!pending.empty()) {
    const auto [a, b] = pending.back();
    pending.pop_back();
    if (b < a + 2) continue;
    const auto [split, farthest] = search.farthest(a, b, distance);
    if (!(farthest > epsilon)) continue;
    is_key[split] = true;
    pending.emplace_back(split, b);
    pending.emplace_back(a, split);
  }
  std::vector<std::size_t> keys;
  for (std::size_t i = 0; i < n; ++i)
    if (is_key[i]) keys.push_back(i);
  return keys;
}

namespace {

using S = CurveSimplificationSettings;

/// epsilon, recorded as null when a count decides instead.
SettingsRow<S> epsilon_row() {
  SettingsRow<S> row =
      number<S>("epsilon", &S::epsilon_fraction, at_least(0), "epsilon_fraction_of_pose_spread",
                "split a segment while a pose is farther than this from its chord, times the pose spread");
  row.value = [](const S& s) {
    return s.count ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.epsilon_fraction);
  };
  return row;
}

const MethodTable<S>& table() {
  static const MethodTable<S> table{
      "simplify",
      "Lim & Thalmann 2001: curve simplification",
      {
          epsilon_row(),
          choice<S>("chord", &S::distance, {{"segment", ChordDistance::segment}, {"time", ChordDistance::time}},
                    "chord", "distance to the straight segment between the keys, or to the pose interpolated in time"),
          flag<S>("ends", &S::report_ends, "report_ends", "also report the first and last kept frames (always keys)"),
          recorded<S>("pose", "16 body points relative to their centroid; RMS point distance"),
          whole_number<S>("count", &S::count, at_least(1), "count",
                          "instead of epsilon: stop at N interior keys, splitting the worst segment first")
              .absent_means("epsilon decides"),
      },
      [](const S& s) -> std::unique_ptr<KeyposeMethod> { return std::make_unique<CurveSimplificationMethod>(s); },
      [](const std::string& method, const S&, const MethodParameters& given) -> Status {
        if (given.contains("count") && given.contains("epsilon")) {
          return usage_error(method + ": count and epsilon both given",
                             "give one: the number of keys, or the error that decides it");
        }
        return {};
      }};
  return table;
}

}  // namespace

const MethodDeclaration& CurveSimplificationMethod::declaration() { return table(); }
std::string CurveSimplificationMethod::name() const { return table().name(); }
nlohmann::ordered_json CurveSimplificationMethod::settings() const { return table().record(settings_); }

std::string CurveSimplificationMethod::label() const {
  std::string out = settings_.count ? "Curve simplification " + std::to_string(*settings_.count)
                                    : "Curve simplification eps=" + short_number(settings_.epsilon_fraction);
  if (settings_.distance == ChordDistance::time) out += " (time chord)";
  return out;
}

Result<std::vector<Keypose>> CurveSimplificationMethod::extract(const MotionAnalysis& analysis,
                                                                const MethodRequest&) const {
  Result<PoseTrajectory> trajectory = pose_trajectory(analysis, "simplify");
  if (!trajectory) return std::move(trajectory).error();
  std::vector<std::size_t> keys;
  if (settings_.count && trajectory->pose_count > 0) {
    keys.push_back(0);
    for (const ErrorSplit& s : split_by_error(*trajectory, 0.0, settings_.count, settings_.distance))
      keys.push_back(s.index);
    if (trajectory->pose_count > 1) keys.push_back(trajectory->pose_count - 1);
  } else {
    const double epsilon = settings_.epsilon_fraction * pose_spread(*trajectory);
    keys = simplify_pose_curve(*trajectory, epsilon, settings_.distance);
  }
  std::vector<Keypose> out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const bool end = i == 0 || i + 1 == keys.size();
    if (end && !settings_.report_ends) continue;
    out.push_back(plain_keypose(analysis, trajectory->first_frame + keys[i]));
  }
  return out;
}

}  // namespace keypose
