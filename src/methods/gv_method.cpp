#include "keypose/methods/gv_method.hpp"

#include "keypose/methods/method_parameters.hpp"

namespace keypose {

Result<std::unique_ptr<KeyposeMethod>> GvMethod::create(const MethodParameters& p) {
  if (Status st = check_parameters("gv", p, {"mode", "smooth", "prominence", "literal"}); !st) return std::move(st).error();
  Result<GvKeyposeSettings> settings = extrema_parameters("gv", p, GvKeyposeSettings{}, "GV");
  if (!settings) return std::move(settings).error();
  return std::unique_ptr<KeyposeMethod>(new GvMethod(*settings));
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
