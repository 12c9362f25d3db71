// keypose plot: the GV curve of one motion with its keyposes (and ground truth) as PNG or SVG.
#include <memory>

#include "commands.hpp"
#include "picture_command.hpp"

namespace keypose::cli {

void add_plot_command(CLI::App& app, CommandRunner& selected) {
  auto command = std::make_shared<PictureCommand>();
  CLI::App* sub = app.add_subcommand(
      "plot", "Draw the GV curve with the keyposes extract finds (same flags), and ground truth, as PNG or SVG");
  add_motion_files_argument(*sub, command->files, "every motion below them drawn into --output-dir");
  sub->add_option("-o,--output", command->output, "One motion: the picture, .png or .svg");
  command->picture_options.add_to(*sub, {"truth", "events"});
  command->batch_options.add_to(*sub, {"output_dir", "format", "jobs", "quiet"});
  command->input.add_to(*sub);
  command->methods.add_to(*sub);
  sub->callback([command, &selected] { selected = [command] { return command->run(PictureKind::curve_plot); }; });
}

}  // namespace keypose::cli
