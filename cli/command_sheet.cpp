// keypose sheet: a contact sheet of stick figures, one per keypose, as PNG or SVG.
#include <memory>

#include "commands.hpp"
#include "picture_command.hpp"

namespace keypose::cli {

void add_sheet_command(CLI::App& app, CommandRunner& selected) {
  auto command = std::make_shared<PictureCommand>();
  CLI::App* sub = app.add_subcommand(
      "sheet", "Draw one stick figure per keypose extract finds (same flags), as a PNG or SVG contact sheet");
  add_motion_files_argument(*sub, command->files, "every motion below them drawn into --output-dir");
  sub->add_option(
      "-o,--output", command->output,
      "One motion: the picture, .png or .svg; more keyposes than a page holds make NAME-1.png, NAME-2.png, ...");
  command->picture_options.add_to(*sub, {"camera", "columns", "per_page", "truth"});
  command->batch_options.add_to(*sub, {"output_dir", "format", "jobs", "quiet"});
  command->input.add_to(*sub);
  command->methods.add_to(*sub);
  sub->callback([command, &selected] { selected = [command] { return command->run(PictureKind::contact_sheet); }; });
}

}  // namespace keypose::cli
