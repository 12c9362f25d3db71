#include "keypose/methods/kinesphere_method.hpp"

#include <algorithm>
#include <limits>

#include "keypose/methods/body_axes.hpp"
#include "keypose/methods/convex_hull.hpp"
#include "keypose/methods/method_parameters.hpp"
#include "keypose/methods/pose_trajectory.hpp"

namespace keypose {

namespace {

/// Product of the extents of `points` along three orthonormal directions.
double box_volume(std::span<const double> points, const Vec3 (&axes)[3]) {
  double volume = 1;
  for (const Vec3& axis : axes) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t j = 0; 3 * j < points.size(); ++j) {
      const double c = dot(axis, {points[3 * j], points[3 * j + 1], points[3 * j + 2]});
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    volume *= hi - lo;
  }
  return volume;
}

}  // namespace

std::string_view to_string(KinesphereShape shape) { return shape == KinesphereShape::hull ? "hull" : "box"; }
std::string_view to_string(BoxAxes axes) { return axes == BoxAxes::body ? "body" : "world"; }

Result<std::vector<double>> kinesphere_volumes(const MotionAnalysis& analysis, KinesphereShape shape, BoxAxes axes) {
  if (Status st = require_body_points(analysis, "kinesphere"); !st) return std::move(st).error();
  std::vector<double> out(analysis.frame_count);
  if (shape == KinesphereShape::hull) {
    for (std::size_t f = 0; f < analysis.frame_count; ++f) {
      Result<double> v = convex_hull_volume(analysis.frame_points(f));
      if (!v) return std::move(v).error();
      out[f] = *v;
    }
    return out;
  }
  if (axes == BoxAxes::world) {
    const Vec3 world[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (std::size_t f = 0; f < analysis.frame_count; ++f) out[f] = box_volume(analysis.frame_points(f), world);
    return out;
  }
  Result<VerticalAxis> vertical = detect_vertical_axis(analysis);
  if (!vertical) return std::move(vertical).error();
  Result<std::vector<BodyAxes>> body = body_axes_per_frame(analysis, *vertical);
  if (!body) return std::move(body).error();
  for (std::size_t f = 0; f < analysis.frame_count; ++f) {
    const BodyAxes& b = (*body)[f];
    const Vec3 frame_axes[3] = {b.frontal, b.vertical, b.lateral};
    out[f] = box_volume(analysis.frame_points(f), frame_axes);
  }
  return out;
}

Result<std::unique_ptr<KeyposeMethod>> KinesphereMethod::create(const MethodParameters& p) {
  const std::string name = "kinesphere";
  if (Status st = check_parameters(name, p, {"volume", "axes", "mode", "smooth", "prominence", "literal"}); !st) {
    return std::move(st).error();
  }
  KinesphereSettings s;
  Result<std::string> volume = choice_parameter(name, p, "volume", {"hull", "box"}, "hull");
  if (!volume) return std::move(volume).error();
  s.shape = *volume == "box" ? KinesphereShape::box : KinesphereShape::hull;
  Result<std::string> axes = choice_parameter(name, p, "axes", {"body", "world"}, "body");
  if (!axes) return std::move(axes).error();
  if (s.shape == KinesphereShape::hull && p.contains("axes")) {
    return usage_error("kinesphere: axes applies to volume=box only", "the hull's volume is the same in every axes");
  }
  s.axes = *axes == "world" ? BoxAxes::world : BoxAxes::body;
  Result<GvKeyposeSettings> extrema = extrema_parameters(name, p, s.extrema, "volume");
  if (!extrema) return std::move(extrema).error();
  s.extrema = *extrema;
  return std::unique_ptr<KeyposeMethod>(new KinesphereMethod(s));
}

std::string KinesphereMethod::label() const {
  std::string out = "Kinesphere " + std::string(to_string(settings_.shape));
  if (settings_.shape == KinesphereShape::box) out += " (" + std::string(to_string(settings_.axes)) + " axes)";
  out += " " + std::string(to_string(settings_.extrema.selection));
  if (settings_.extrema.is_literal()) out += " (literal)";
  return out;
}

nlohmann::ordered_json KinesphereMethod::settings() const {
  nlohmann::ordered_json j;
  j["method"] = "kinesphere";
  j["volume"] = std::string(to_string(settings_.shape));
  if (settings_.shape == KinesphereShape::box) {
    j["axes"] = std::string(to_string(settings_.axes));
    if (settings_.axes == BoxAxes::body) {
      j["body_axes"] = "per frame: vertical = world axis nearest the mean upper-minus-lower body vector; "
                       "lateral = horizontal shoulder line";
    }
  }
  j["mode"] = std::string(to_string(settings_.extrema.selection));
  j["literal"] = settings_.extrema.is_literal();
  j["smoothing_sigma_s"] = settings_.extrema.smoothing_sigma_seconds;
  j["min_prominence_ln_volume"] = settings_.extrema.min_prominence;
  return j;
}

Result<std::vector<Keypose>> KinesphereMethod::extract(const MotionAnalysis& analysis, const MethodRequest&) const {
  Result<std::vector<double>> volumes = kinesphere_volumes(analysis, settings_.shape, settings_.axes);
  if (!volumes) return std::move(volumes).error();
  // The GV extractor works on any positive per-frame signal: ln, smoothing, extrema, prominence.
  std::vector<Keypose> out =
      extract_gv_keyposes(*volumes, analysis.first_frame, analysis.header.frame_time, settings_.extrema);
  for (Keypose& k : out) k.gv = analysis.gv[k.frame];
  return out;
}

}  // namespace keypose
