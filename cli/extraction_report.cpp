#include "extraction_report.hpp"

namespace keypose::cli {

Json extraction_report(const MotionAnalysis& analysis, const KeyposeMethod& method, const InputOptions& input,
                       std::span<const Keypose> keyposes) {
  Json report = analysis_json(analysis);
  Json settings = method.settings();
  settings["input"] = input.settings_json();
  report["settings"] = std::move(settings);
  report["keyposes"] = keyposes_json(keyposes);
  return report;
}

}  // namespace keypose::cli
