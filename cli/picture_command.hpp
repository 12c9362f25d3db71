// What `plot` and `sheet` share: their options, and drawing one motion's picture or a batch of
// them (files and folders into an output folder), with the checks of their flags.
#pragma once

#include <string>
#include <vector>

#include "command_options.hpp"
#include "keypose/app/batch_settings.hpp"
#include "keypose/app/picture_batch.hpp"
#include "keypose/app/picture_settings.hpp"

namespace keypose::cli {

struct PictureCommand {
  std::vector<std::string> files;
  std::string output;
  InputOptions input;
  MethodOptions methods;
  SettingOptions<PictureSettings> picture_options{picture_settings_table()};
  SettingOptions<BatchSettings> batch_options{batch_settings_table()};

  /// Draws `kind` (a curve plot or a contact sheet): one motion's picture at --output, printing
  /// what was written, or a batch into --output-dir. Returns the exit code.
  [[nodiscard]] int run(PictureKind kind) const;
};

}  // namespace keypose::cli
