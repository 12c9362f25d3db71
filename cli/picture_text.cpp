#include "picture_text.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "report_table.hpp"

namespace keypose::cli {

std::string picture_title(const MotionAnalysis& analysis, const std::string& trial, const std::string& category) {
  const std::string name = trial.empty() ? std::filesystem::path(analysis.header.file).stem().string() : trial;
  return name + (category.empty() ? "" : " (" + category + ")") + "  \u00b7  " + analysis.header.file;
}

std::string picture_subtitle(const KeyposeMethod& method, const MotionAnalysis& analysis) {
  return fmt::format("{}  \u00b7  {} frames at {:g} fps", describe(method), analysis.frame_count, analysis.header.fps());
}

}  // namespace keypose::cli
