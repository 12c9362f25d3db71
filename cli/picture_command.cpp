#include "picture_command.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "keypose/app/pictures.hpp"
#include "keypose/core/printable_text.hpp"
#include "keypose/render/image_format.hpp"

#include "batch_summary.hpp"
#include "output.hpp"
#include "progress_bar.hpp"

namespace keypose::cli {

namespace {

/// Checks the batch settings against `output` (-o, for one motion) and `files`; runs the batch
/// when it is one and returns its exit code; nullopt when the command is for one motion.
std::optional<int> run_if_picture_batch(const std::vector<std::string>& files, const std::string& output,
                                        const BatchSettings& batch, PictureBatchOptions options,
                                        const InputSettings& input,
                                        const Result<std::unique_ptr<KeyposeMethod>>& method) {
  if (!is_batch(files, batch)) {
    if (Status st = check_one_motion(batch); !st) return fail(st.error());
    if (output.empty()) {
      return fail(make_error(ErrorKind::bad_usage, {}, "no picture to write", "name it with -o FILE.png or FILE.svg"));
    }
    return std::nullopt;
  }
  if (!output.empty()) {
    return fail(make_error(ErrorKind::bad_usage, {}, "-o is for one motion; a batch draws into a folder",
                           "give --output-dir DIR (and --format png|svg)"));
  }
  if (!options.picture.truth.empty()) {
    return fail(make_error(ErrorKind::bad_usage, {}, "--truth is for one motion", "draw the batch without it"));
  }
  if (options.picture.events) {
    return fail(make_error(ErrorKind::bad_usage, {}, "--events is for one motion", "draw the batch without it"));
  }
  std::vector<SkippedEntry> skipped;
  Result<std::vector<MotionInput>> motions = batch_motions(files, batch, &skipped);
  if (!motions) return fail(motions.error());
  if (!method) return fail(method.error());
  options.output_dir = batch.output_dir;
  options.extension = "." + std::string(word_of(image_format_words, batch.format.value_or(ImageFormat::png)));
  options.jobs = batch.jobs;
  BatchProgress progress(motions->size(), !batch.quiet && ProgressBar::stderr_is_terminal(), !batch.quiet);
  Result<PictureBatchSummary> summary = run_picture_batch(*motions, options, input, **method, &progress);
  progress.finish();
  if (!summary) return fail(summary.error());
  const PictureBatchSummary& s = *summary;
  std::string text = fmt::format("keypose: {} of {} motions drawn into {} ({} files) in {:.2f} s", s.written, s.total,
                                 batch.output_dir, s.files, s.seconds);
  return finish_batch(std::move(text), batch_notes(skipped, s.stale_removed), s.repeated_warnings, s.failures,
                      batch.quiet);
}

}  // namespace

int PictureCommand::run(PictureKind kind) const {
  Result<InputSettings> input_settings = input.settings();
  if (!input_settings) return fail(input_settings.error());
  Result<PictureSettings> picture = picture_options.settings();
  if (!picture) return fail(picture.error());
  Result<BatchSettings> batch = batch_options.settings();
  if (!batch) return fail(batch.error());
  Result<std::unique_ptr<KeyposeMethod>> method = methods.method();
  PictureBatchOptions options;
  options.kind = kind;
  options.picture = *picture;
  if (std::optional<int> code = run_if_picture_batch(files, output, *batch, options, *input_settings, method)) {
    return *code;
  }
  if (Result<ImageFormat> format = image_format_for_path(output); !format) return fail(format.error());
  if (!method) return fail(method.error());
  Result<DrawnPicture> drawn = kind == PictureKind::curve_plot
                                   ? draw_motion_curve(files.front(), *input_settings, **method, *picture, output)
                                   : draw_motion_sheet(files.front(), *input_settings, **method, *picture, output);
  if (!drawn) return fail(drawn.error());
  print_warnings(drawn->warnings);
  if (stdout_is_terminal()) {
    const std::vector<std::string>& written = drawn->files;
    if (written.size() <= 1) {
      std::printf("written: %s (%zu keyposes)\n", printable_name(output).c_str(), drawn->keyposes);
    } else {
      std::printf("written: %s ... %s (%zu keyposes, %zu pages of at most %zu)\n",
                  printable_name(written.front()).c_str(), printable_name(written.back()).c_str(), drawn->keyposes,
                  written.size(), picture->per_page);
    }
  }
  return exit_ok;
}

}  // namespace keypose::cli
