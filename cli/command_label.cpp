// keypose label: ground-truth keyposes of one motion by a documented kinematic rule
// (evaluation/labelling_rules.hpp), written as a ground-truth file.
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "keypose/evaluation/ground_truth.hpp"
#include "keypose/evaluation/labelling_rules.hpp"
#include "output.hpp"

namespace keypose::cli {

namespace {

struct LabelCommand {
  std::string rule;
  std::string file;
  std::string asf;
  std::optional<double> fps;
  std::string trial;
  std::string category;
  std::string output;

  int run() const {
    const LabellingRule* chosen = find_labelling_rule(rule);
    if (!chosen) {
      std::string names;
      for (const LabellingRule& r : labelling_rules()) names += (names.empty() ? "" : ", ") + r.name;
      return fail(make_error(ErrorKind::bad_usage, {}, "unknown labelling rule '" + rule + "'", "known rules: " + names));
    }
    MotionOpenOptions open;
    open.asf = asf;
    open.fps = fps;
    Result<LabellingMotion> motion = load_labelling_motion(file, open);
    if (!motion) return fail(motion.error());
    print_warnings(motion->warnings);
    Result<std::vector<LabelledFrame>> labels = chosen->apply(*motion);
    if (!labels) return fail(labels.error());

    GroundTruth gt;
    gt.trial = trial.empty() ? std::filesystem::path(file).stem().string() : trial;
    gt.category = category.empty() ? chosen->category : category;
    gt.periodic = chosen->periodic;
    gt.motion_file = file;
    gt.skeleton_file = motion->header.skeleton_file;
    gt.fps = motion->header.fps();
    gt.criterion = chosen->criterion;
    gt.labelling = "keypose label " + chosen->name + " (rule: " + chosen->description + ")";
    gt.frame_indexing =
        "0-based index into every frame of the motion file, as `keypose extract` counts them; " +
        (motion->first_frame > 0 ? fmt::format("frames 0..{} are a leading T-pose / rest pose ({}), counted but never labelled",
                                               motion->first_frame - 1, motion->skip_reason)
                                 : std::string("this file has no leading T-pose"));
    for (const LabelledFrame& l : *labels) gt.keyposes.push_back({l.frame, l.label});

    const std::string folder =
        output.empty() || output == "-" ? std::string(".") : std::filesystem::path(output).parent_path().string();
    if (Status st = emit(output, format_ground_truth(gt, folder)); !st) return fail(st.error());
    if (!output.empty() && output != "-") {
      std::string summary = fmt::format("{}: {} keyposes by rule '{}' ({} frames at {:g} fps)\n", gt.trial,
                                        gt.keyposes.size(), chosen->name, motion->frame_count, gt.fps);
      for (const GroundTruthKeypose& k : gt.keyposes) {
        summary += fmt::format("  {:>6}  {:>8.3f} s  {}\n", k.frame, static_cast<double>(k.frame) / gt.fps, k.label);
      }
      std::fputs(summary.c_str(), stdout);
    }
    return exit_ok;
  }
};

}  // namespace

void add_label_command(CLI::App& app, CommandRunner& selected) {
  auto command = std::make_shared<LabelCommand>();
  std::string names;
  for (const LabellingRule& r : labelling_rules()) names += (names.empty() ? "" : ", ") + r.name;
  CLI::App* sub = app.add_subcommand(
      "label", "Label ground-truth keyposes of a motion by a kinematic rule (the paper's Table 2), as a ground-truth file");
  sub->add_option("RULE", command->rule, "Labelling rule: " + names)->required();
  sub->add_option("FILE", command->file, "Motion file: .bvh, or .amc (with --asf or a CMU-named .asf beside it)")
      ->required();
  sub->add_option("--asf", command->asf, "ASF skeleton of an AMC motion (default: found by CMU naming)");
  sub->add_option("--fps", command->fps, "Frame rate; overrides a BVH Frame Time; AMC default 120 (CMU)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--trial", command->trial, "Trial id written into the file (default: the motion file's stem)");
  sub->add_option("--category", command->category, "Motion category written into the file (default: the rule's)");
  sub->add_option("-o,--output", command->output, "Write the ground-truth JSON here (atomically) instead of standard output");
  sub->callback([command, &selected] { selected = [command] { return command->run(); }; });
}

}  // namespace keypose::cli
