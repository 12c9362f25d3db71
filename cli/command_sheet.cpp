// keypose sheet: a contact sheet of stick figures, one per keypose, as PNG or SVG.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "commands.hpp"
#include "extraction_options.hpp"
#include "figure_poses.hpp"
#include "ground_truth_check.hpp"
#include "input_options.hpp"
#include "keypose/render/contact_sheet.hpp"
#include "keypose/render/image_format.hpp"
#include "output.hpp"
#include "picture_text.hpp"

namespace keypose::cli {

namespace {

CameraView parse_view(const std::string& name) {
  if (name == "front") return CameraView::front;
  if (name == "side") return CameraView::side;
  return CameraView::automatic;
}

/// The lowest body point of the kept frames, along `up`: the ground the figures stand on.
double ground_height(const MotionAnalysis& a, Vec3 up) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t f = a.first_frame; f < a.frame_count; ++f) {
    const std::span<const double> p = a.frame_points(f);
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) lowest = std::min(lowest, dot({p[i], p[i + 1], p[i + 2]}, up));
  }
  return std::isfinite(lowest) ? lowest : 0;
}

struct SheetCommand {
  std::string file;
  std::string output;
  std::size_t columns = 0;
  std::string camera = "auto";
  std::string truth_file;
  InputOptions input;
  ExtractionOptions extraction;

  int run() const {
    if (Result<ImageFormat> format = image_format_for_path(output); !format) return fail(format.error());
    Result<std::unique_ptr<KeyposeMethod>> method = extraction.make();
    if (!method) return fail(method.error());
    Result<MotionAnalysis> analysis = load_motion(file, input, true);
    if (!analysis) return fail(analysis.error());
    const MotionAnalysis& a = *analysis;
    print_warnings(a.warnings);
    // The figures: what the method extracts, or with --truth the ground-truth keyposes and
    // their labels (to check a labelling rule by eye).
    Result<std::vector<Keypose>> keyposes = std::vector<Keypose>{};
    std::vector<std::string> labels;
    std::string what;
    if (truth_file.empty()) {
      keyposes = (*method)->extract(a, {});
      if (!keyposes) return fail(keyposes.error());
      what = picture_subtitle(**method, a);
    } else {
      Result<GroundTruth> truth = read_ground_truth(truth_file);
      if (!truth) return fail(truth.error());
      Warnings warnings;
      if (Status st = check_truth(*truth, a, warnings); !st) return fail(st.error());
      print_warnings(warnings);
      for (const GroundTruthKeypose& k : truth->keyposes) {
        keyposes->push_back({k.frame, a.time(k.frame), KeyposeKind::key, a.gv[k.frame]});
        labels.push_back(k.label);
      }
      what = "ground truth " + truth_file + " (" + truth->criterion + ")";
    }

    const std::size_t stride = 3 * a.point_count();
    const std::span<const double> kept = std::span<const double>(a.body_points).subspan(a.first_frame * stride);
    Result<Camera> cam = choose_camera(kept, a.points, parse_view(camera));
    if (!cam) {
      Error e = std::move(cam).error();
      e.where = SourceLocation{file, 0, 0};
      return fail(e);
    }
    std::vector<std::size_t> frames;
    for (const Keypose& k : *keyposes) frames.push_back(k.frame);
    Result<std::vector<StickFigurePose>> poses = read_figure_poses(file, input, a, frames);
    if (!poses) return fail(poses.error());

    ContactSheet sheet;
    sheet.title = "Keyposes of " + picture_title(a);
    sheet.subtitle = fmt::format("{}  \u00b7  {}  \u00b7  {} keyposes", what, cam->description(), keyposes->size());
    sheet.camera = *cam;
    sheet.ground_height = ground_height(a, cam->up);
    sheet.columns = columns;
    for (std::size_t i = 0; i < keyposes->size(); ++i) {
      const Keypose& k = (*keyposes)[i];
      sheet.figures.push_back({(*poses)[i], fmt::format("frame {}  \u00b7  {:.2f} s", k.frame, k.time), k.kind,
                               labels.empty() ? std::string() : labels[i]});
    }
    if (Status st = render_contact_sheet(sheet, output); !st) return fail(st.error());
    if (stdout_is_terminal()) std::printf("written: %s (%zu keyposes)\n", output.c_str(), keyposes->size());
    return exit_ok;
  }
};

}  // namespace

void add_sheet_command(CLI::App& app, CommandRunner& selected) {
  auto command = std::make_shared<SheetCommand>();
  CLI::App* sub = app.add_subcommand(
      "sheet", "Draw one stick figure per keypose extract finds (same flags), as a PNG or SVG contact sheet");
  sub->add_option("FILE", command->file, "Motion file: .bvh, or .amc with its ASF")->required();
  sub->add_option("-o,--output", command->output, "The picture: .png or .svg")->required();
  sub->add_option("--columns", command->columns, "Figures per row (default: up to 8)")->check(CLI::Range(1, 100));
  sub->add_option("--camera", command->camera,
                  "front, side (from the right), or auto: side when the body moves more forward-back than sideways")
      ->check(CLI::IsMember({"front", "side", "auto"}))
      ->capture_default_str();
  sub->add_option("--truth", command->truth_file,
                  "Draw the ground-truth keyposes of this file (data/groundtruth/*.json) with their labels, "
                  "instead of extracting");
  command->input.add_to(*sub);
  command->extraction.add_to(*sub);
  sub->callback([command, &selected] { selected = [command] { return command->run(); }; });
}

}  // namespace keypose::cli
