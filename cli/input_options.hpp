// Options every command that reads a motion shares, and loading with them.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "keypose/core/motion_analysis.hpp"
#include "keypose/io/analysis_json.hpp"
#include "keypose/readers/motion_file.hpp"

namespace keypose::cli {

struct InputOptions {
  std::string asf;
  std::optional<double> fps;
  std::string mapping_file;
  std::string missing_points = "substitute";
  std::optional<std::size_t> skip_frames;
  bool keep_all_frames = false;
  std::string position_channels = "replace";
  std::string root;
  bool keep_complete_frames = false;

  /// Registers the options on a command.
  void add_to(CLI::App& command);
  /// The reading settings, as recorded in every output.
  [[nodiscard]] Json settings_json() const;
};

/// The reading options the flags describe (for commands that open the file themselves).
[[nodiscard]] MotionOpenOptions motion_open_options(const InputOptions& options);

/// Opens and analyses `path` with the options. keep_body_points as the command needs;
/// `asf_cache` shares ASF skeletons between the motions of a batch.
[[nodiscard]] Result<MotionAnalysis> load_motion(const std::string& path, const InputOptions& options,
                                                 bool keep_body_points, AsfCache* asf_cache = nullptr);

}  // namespace keypose::cli
