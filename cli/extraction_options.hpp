// Options choosing and tuning the keypose extractor.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "keypose/core/gv_keyposes.hpp"
#include "keypose/io/analysis_json.hpp"

namespace keypose::cli {

struct ExtractionOptions {
  std::string mode = "max";
  bool literal = false;
  double smooth_seconds = GvKeyposeSettings{}.smoothing_sigma_seconds;
  double min_prominence = GvKeyposeSettings{}.min_prominence;

  void add_to(CLI::App& command);
  [[nodiscard]] GvKeyposeSettings settings() const;
  /// Everything that decides the result, as recorded in every output.
  [[nodiscard]] Json settings_json() const;
};

[[nodiscard]] ExtremaSelection parse_selection(const std::string& mode);

}  // namespace keypose::cli
