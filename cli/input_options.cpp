#include "input_options.hpp"

#include "keypose/readers/mapping_file.hpp"

namespace keypose::cli {

void InputOptions::add_to(CLI::App& command) {
  command.add_option("--asf", asf, "ASF skeleton of an AMC motion (default: found by CMU naming, 07_01.amc -> 07.asf)");
  command.add_option("--fps", fps, "Frame rate; overrides a BVH Frame Time; AMC default 120 (CMU)")
      ->check(CLI::PositiveNumber);
  command.add_option("--mapping", mapping_file, "JSON file naming the joint of body points (see README)");
  command.add_option("--missing-points", missing_points,
                     "When a rig has no finger or toe joint: substitute (the wrist/ankle stands in), drop, fail")
      ->check(CLI::IsMember({"substitute", "drop", "fail"}))
      ->default_str("substitute");
  command.add_option("--skip-frames", skip_frames, "Skip this many leading frames (instead of detecting a T-pose)");
  command.add_flag("--keep-all-frames", keep_all_frames, "Do not detect and skip a leading T-pose / rest pose");
  command.add_option("--position-channels", position_channels,
                     "BVH position channels replace the OFFSET (Blender's reading) or add to it (three.js's)")
      ->check(CLI::IsMember({"replace", "add"}))
      ->default_str("replace");
  command.add_option("--root", root, "The ROOT to use when a BVH file has several");
  command.add_flag("--keep-complete-frames", keep_complete_frames,
                   "On a truncated BVH, keep the complete frames instead of refusing the file");
}

Json InputOptions::settings_json() const {
  Json s;
  s["fps_option"] = fps ? Json(*fps) : Json(nullptr);
  s["mapping_file"] = mapping_file.empty() ? Json(nullptr) : Json(mapping_file);
  s["missing_points"] = missing_points;
  s["rest_pose"] = skip_frames ? "skip " + std::to_string(*skip_frames) + " frames"
                               : (keep_all_frames ? std::string("keep all frames") : std::string("detect and skip"));
  s["position_channels"] = position_channels;
  if (!root.empty()) s["root"] = root;
  s["keep_complete_frames"] = keep_complete_frames;
  return s;
}

MotionOpenOptions motion_open_options(const InputOptions& options) {
  MotionOpenOptions open;
  open.asf = options.asf;
  open.fps = options.fps;
  open.bvh.position_mode =
      options.position_channels == "add" ? PositionChannelMode::add : PositionChannelMode::replace;
  open.bvh.root = options.root;
  open.bvh.keep_complete_frames = options.keep_complete_frames;
  return open;
}

Result<MotionAnalysis> load_motion(const std::string& path, const InputOptions& options, bool keep_body_points,
                                   AsfCache* asf_cache) {
  MotionOpenOptions open = motion_open_options(options);
  open.asf_cache = asf_cache;
  AnalysisOptions analysis;
  analysis.keep_body_points = keep_body_points;
  analysis.skip_frames = options.skip_frames;
  analysis.detect_rest_pose = !options.keep_all_frames;
  analysis.missing_points = options.missing_points == "drop"   ? MissingPointPolicy::drop
                            : options.missing_points == "fail" ? MissingPointPolicy::fail
                                                               : MissingPointPolicy::substitute;
  if (!options.mapping_file.empty()) {
    Result<std::vector<MappingOverride>> mapping = read_mapping_file(options.mapping_file);
    if (!mapping) return std::move(mapping).error();
    analysis.mapping = std::move(mapping).value();
  }

  Warnings warnings;
  Result<std::unique_ptr<FrameSource>> source = open_motion(path, open, warnings);
  if (!source) return std::move(source).error();
  return analyze_motion(**source, analysis, std::move(warnings));
}

}  // namespace keypose::cli
