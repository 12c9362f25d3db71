#include "keypose/methods/gv_method.hpp"

#include "keypose/methods/method_parameters.hpp"

namespace keypose {

Result<std::unique_ptr<KeyposeMethod>> GvMethod::create(const MethodParameters& p) {
  if (Status st = check_parameters("gv", p, {"mode", "smooth", "prominence", "literal"}); !st) return std::move(st).error();
  Result<ExtremaSelection> mode = mode_parameter("gv", p, ExtremaSelection::maxima);
  if (!mode) return std::move(mode).error();
  Result<bool> literal = flag_parameter("gv", p, "literal", false);
  if (!literal) return std::move(literal).error();
  if (*literal) {
    if (p.contains("smooth") || p.contains("prominence")) {
      return make_error(ErrorKind::bad_usage, {}, "gv: literal=true takes no smoothing or prominence",
                        "the literal method is every extremum of the raw GV");
    }
    return std::unique_ptr<KeyposeMethod>(new GvMethod(GvKeyposeSettings::literal(*mode)));
  }
  const GvKeyposeSettings defaults;
  Result<double> smooth = number_parameter("gv", p, "smooth", defaults.smoothing_sigma_seconds, 0);
  if (!smooth) return std::move(smooth).error();
  Result<double> prominence = number_parameter("gv", p, "prominence", defaults.min_prominence, 0);
  if (!prominence) return std::move(prominence).error();
  return std::unique_ptr<KeyposeMethod>(new GvMethod({*mode, *smooth, *prominence}));
}

std::string GvMethod::label() const {
  std::string out = "GV " + std::string(to_string(settings_.selection));
  if (settings_.is_literal()) out += " (literal)";
  return out;
}

nlohmann::ordered_json GvMethod::settings() const {
  nlohmann::ordered_json j;
  j["method"] = "gv";
  j["mode"] = std::string(to_string(settings_.selection));
  j["literal"] = settings_.is_literal();
  j["smoothing_sigma_s"] = settings_.smoothing_sigma_seconds;
  j["min_prominence_ln_gv"] = settings_.min_prominence;
  return j;
}

Result<std::vector<Keypose>> GvMethod::extract(const MotionAnalysis& analysis, const MethodRequest&) const {
  return extract_gv_keyposes(analysis.gv, analysis.first_frame, analysis.header.frame_time, settings_);
}

}  // namespace keypose
