// keypose extract: the keyposes of one motion, as a table, JSON or CSV.
#include <fmt/format.h>

#include "commands.hpp"
#include "extraction_options.hpp"
#include "input_options.hpp"
#include "output.hpp"
#include "report_table.hpp"

namespace keypose::cli {

namespace {

struct ExtractCommand {
  std::string file;
  std::string output;
  std::string format;
  InputOptions input;
  ExtractionOptions extraction;

  int run() const {
    Result<OutputFormat> chosen = choose_format(format, output);
    if (!chosen) return fail(chosen.error());
    Result<std::unique_ptr<KeyposeMethod>> method = extraction.make();
    if (!method) return fail(method.error());
    Result<MotionAnalysis> analysis = load_motion(file, input, (*method)->needs_body_points());
    if (!analysis) return fail(analysis.error());
    print_warnings(analysis->warnings);
    Result<std::vector<Keypose>> keyposes = (*method)->extract(*analysis, {});
    if (!keyposes) return fail(keyposes.error());

    Json report = analysis_json(*analysis);
    Json all_settings = (*method)->settings();
    all_settings["input"] = input.settings_json();
    report["settings"] = all_settings;
    report["keyposes"] = keyposes_json(*keyposes);

    const std::string table = keypose_table(*analysis, *keyposes, describe(**method));
    std::string content;
    switch (*chosen) {
      case OutputFormat::json: content = report.dump(2) + "\n"; break;
      case OutputFormat::csv: {
        Json preamble;
        preamble["source"] = report["source"];
        preamble["frames"] = report["frames"];
        preamble["skipped_frames"] = report["skipped_frames"]["frames"].dump();
        preamble["body_points"] = report["body_points"]["convention"];
        preamble["settings"] = all_settings;
        content = keyposes_csv(*keyposes, preamble);
        break;
      }
      case OutputFormat::table: content = table; break;
    }
    if (Status st = emit(output, content); !st) return fail(st.error());
    if (!output.empty() && output != "-" && stdout_is_terminal() && *chosen != OutputFormat::table) {
      std::fputs(table.c_str(), stdout);
      std::printf("written: %s\n", output.c_str());
    }
    return exit_ok;
  }
};

}  // namespace

void add_extract_command(CLI::App& app, CommandRunner& selected) {
  auto command = std::make_shared<ExtractCommand>();
  CLI::App* sub = app.add_subcommand("extract", "Find the keyposes of a motion (BVH, or AMC with its ASF)");
  sub->add_option("FILE", command->file, "Motion file: .bvh, or .amc (with --asf or a CMU-named .asf beside it)")
      ->required();
  sub->add_option("-o,--output", command->output, "Write here (.json or .csv) instead of standard output");
  sub->add_option("--format", command->format, "table, json or csv (default: from -o, else table on a terminal, json otherwise)")
      ->check(CLI::IsMember({"table", "json", "csv"}));
  command->input.add_to(*sub);
  command->extraction.add_to(*sub);
  sub->callback([command, &selected] { selected = [command] { return command->run(); }; });
}

}  // namespace keypose::cli
