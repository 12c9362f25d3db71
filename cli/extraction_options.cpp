#include "extraction_options.hpp"

namespace keypose::cli {

ExtremaSelection parse_selection(const std::string& mode) {
  if (mode == "min") return ExtremaSelection::minima;
  if (mode == "both") return ExtremaSelection::both;
  return ExtremaSelection::maxima;
}

void ExtractionOptions::add_to(CLI::App& command) {
  command.add_option("--mode", mode, "Keyposes at GV maxima (the paper's best), minima, or both")
      ->check(CLI::IsMember({"max", "min", "both"}))
      ->default_str("max");
  CLI::Option* literal_flag = command.add_flag("--literal", literal,
                   "The paper's literal method: every local extremum of the raw GV, no smoothing, no prominence");
  command.add_option("--smooth", smooth_seconds, "Gaussian smoothing of ln GV, sigma in seconds (0 = off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->excludes(literal_flag);
  command.add_option("--min-prominence", min_prominence, "Minimum prominence of an extremum in ln GV (0 = off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->excludes(literal_flag);
}

GvKeyposeSettings ExtractionOptions::settings() const {
  const ExtremaSelection selection = parse_selection(mode);
  if (literal) return GvKeyposeSettings::literal(selection);
  return {selection, smooth_seconds, min_prominence};
}

Json ExtractionOptions::settings_json() const {
  const GvKeyposeSettings s = settings();
  Json j;
  j["method"] = "gv-extrema";
  j["mode"] = std::string(to_string(s.selection));
  j["literal"] = s.is_literal();
  j["smoothing_sigma_s"] = s.smoothing_sigma_seconds;
  j["min_prominence_ln_gv"] = s.min_prominence;
  return j;
}

}  // namespace keypose::cli
