#include "keypose/readers/trc_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "keypose/core/file_names.hpp"
#include "keypose/core/limits.hpp"
#include "keypose/core/setting_names.hpp"
#include "marker_labels.hpp"

namespace keypose {

namespace {

struct Field {
  std::string_view text;
  int column = 0;  ///< From 1.
};

/// The fields of a line: separated by tabs (an empty field is a value that is not there);
/// a line without a tab is split at runs of spaces.
void split_fields(std::string_view line, std::vector<Field>& out) {
  out.clear();
  const bool tabs = line.find('\t') != std::string_view::npos;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i < line.size() && line[i] != (tabs ? '\t' : ' ')) continue;
    std::string_view f = line.substr(start, i - start);
    std::size_t lead = 0;
    while (lead < f.size() && (f[lead] == ' ' || f[lead] == '\r')) ++lead;
    std::size_t end = f.size();
    while (end > lead && (f[end - 1] == ' ' || f[end - 1] == '\r')) --end;
    if (tabs || end > lead) out.push_back({f.substr(lead, end - lead), static_cast<int>(start + lead + 1)});
    start = i + 1;
  }
}

bool is_nan_text(std::string_view s) {
  const std::string l = ascii_lower(s);
  return l == "nan" || l == "-nan" || l == "+nan";
}

class TrcSource final : public MarkerFrameSource {
 public:
  [[nodiscard]] const Skeleton& skeleton() const override { return skeleton_; }
  [[nodiscard]] const MotionHeader& header() const override { return header_; }
  [[nodiscard]] const MarkerTakeInfo& take() const override { return take_; }
  Warnings take_warnings() override { return std::exchange(warnings_, {}); }
  void select_joints(std::span<const int> joints) override { selection_.assign(joints.begin(), joints.end()); }

  Result<bool> read_frame(std::span<double> values) override;
  [[nodiscard]] std::optional<std::size_t> frames_left_estimate() const override {
    return scanner_->records_left(data_start_, rows_);
  }
  [[nodiscard]] std::size_t values_per_frame() const override {
    return selection_.empty() ? skeleton_.channel_count() : 3 * selection_.size();
  }

  static Result<std::unique_ptr<MarkerFrameSource>> open(std::unique_ptr<TextScanner> scanner,
                                                         const MarkerFileOptions& options);

 private:
  Error error_at(int column, std::string message, std::string hint = {}) const {
    return make_error(ErrorKind::bad_input, SourceLocation{header_.file, line_, column}, std::move(message),
                      std::move(hint));
  }
  /// The next line that is not blank; false at the end of the file.
  bool next_line(std::string_view& line);
  Status read_header(const MarkerFileOptions& options);
  void finish();

  std::unique_ptr<TextScanner> scanner_;
  Skeleton skeleton_;
  MotionHeader header_;
  MarkerTakeInfo take_;
  Warnings warnings_;
  std::vector<Field> fields_;
  std::vector<int> selection_;  ///< The joints read, in order; empty: every one.
  std::vector<double> row_;     ///< Every marker of a row, when some are selected.
  std::size_t markers_ = 0;
  std::size_t rows_ = 0, rows_with_more_ = 0;
  std::uint64_t data_start_ = 0;  ///< Where the first row began (frames_left_estimate).
  std::optional<std::size_t> declared_rows_;
  int line_ = 0;
  bool ended_ = false;
};

bool TrcSource::next_line(std::string_view& line) {
  for (;;) {
    if (scanner_->at_end()) return false;
    line_ = scanner_->line();
    line = scanner_->rest_of_line();
    scanner_->skip_line();
    if (line.find_first_not_of(" \t\r") != std::string_view::npos) return true;
  }
}

Status TrcSource::read_header(const MarkerFileOptions& options) {
  if (Status st = scanner_->check_text_start(); !st) return st;
  std::string_view line;
  if (!next_line(line) || !ascii_lower(line).starts_with("pathfiletype")) {
    return error_at(1, "not a TRC file: it does not start with a PathFileType line",
                    "a TRC file starts with \"PathFileType 4 (X/Y/Z) NAME\", then the rate and counts");
  }
  std::string_view keys_line, values_line;
  if (!next_line(keys_line) || !next_line(values_line)) {
    return error_at(1, "the file ends in its header, before the line of rates and counts");
  }
  std::vector<Field> keys, values;
  split_fields(keys_line, keys);
  split_fields(values_line, values);
  std::map<std::string, Field> header;
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) header[ascii_lower(keys[i].text)] = values[i];
  const auto number = [&](const char* key, double& out) -> Status {
    const auto it = header.find(key);
    if (it == header.end()) return Status();
    if (parse_number(it->second.text, out) != NumberProblem::none) {
      return error_at(it->second.column, fmt::format("the header's {} is '{}', not a number", key, it->second.text));
    }
    return Status();
  };
  double rate = 0, camera_rate = 0, frames = -1, markers = -1;
  for (auto [key, out] : {std::pair{"datarate", &rate}, std::pair{"camerarate", &camera_rate},
                          std::pair{"numframes", &frames}, std::pair{"nummarkers", &markers}}) {
    if (Status st = number(key, *out); !st) return st;
  }
  const int counts_line = line_;
  std::string_view names_line;
  if (!next_line(names_line)) return error_at(1, "the file ends in its header, before the line of marker names");
  const int names_line_number = line_;
  std::vector<Field> names;
  split_fields(names_line, names);
  if (names.size() < 2 || ascii_lower(names[0].text).rfind("frame", 0) != 0) {
    return error_at(1, "the fourth line should name the columns: Frame#, Time, then each marker",
                    "is this a TRC file? Its header has five lines");
  }
  std::vector<std::string> labels;
  for (std::size_t i = 2; i < names.size(); i += 3) labels.emplace_back(names[i].text);
  while (!labels.empty() && labels.back().empty()) labels.pop_back();
  std::string_view axes_line;
  if (!next_line(axes_line)) return error_at(1, "the file ends in its header, before the line X1 Y1 Z1 ...");
  std::vector<Field> axes;
  split_fields(axes_line, axes);
  if (axes.empty() || axes.back().text.empty() ||
      (axes.back().text[0] != 'X' && axes.back().text[0] != 'Z' && axes.back().text[0] != 'x' &&
       axes.back().text[0] != 'z')) {
    // The line of coordinate names is what the fifth line must be; a data row here means it is missing.
    return error_at(1, "the fifth line should name the coordinates (X1 Y1 Z1 X2 ...)");
  }
  // The columns the header names coordinates for (X1 Y1 Z1 ...), at least those it names markers for.
  markers_ = std::max(labels.size(), (axes.size() >= 2 ? axes.size() - 2 : 0) / 3);
  if (markers >= 0 && static_cast<std::size_t>(markers) != markers_) {
    warnings_.push_back(
        {SourceLocation{header_.file, counts_line, 0},
         fmt::format("the header's NumMarkers is {}, but lines {} and {} name the columns of {}; {} are "
                     "read",
                     markers, names_line_number, names_line_number + 1, markers_, markers_)});
  }
  labels.resize(markers_);
  if (frames >= 0 && frames < 1e9) {
    declared_rows_ = static_cast<std::size_t>(frames);
    header_.declared_frames = declared_rows_;
  }

  if (options.fps) {
    header_.frame_rate_source = spelled("fps");
    rate = *options.fps;
  } else {
    if (!(rate > 0) || !std::isfinite(rate)) rate = camera_rate;
    if (!(rate > 0) || !std::isfinite(rate) || rate > 1e6) {
      return error_at(1, "the header gives no DataRate (frames per second)",
                      "give the rate with " + spelled("fps", "RATE"));
    }
    header_.frame_rate_source = "file";
    header_.frame_time_in_file = 1.0 / rate;
  }
  if (Status st = options.fps
                      ? check_frame_rate(rate, ErrorKind::bad_usage, {}, spelled("fps", fmt::format("{:g}", rate)),
                                         "give the rate the motion was recorded at, in frames per second")
                      : check_frame_rate(rate, ErrorKind::bad_input, SourceLocation{header_.file, line_, 1},
                                         fmt::format("the DataRate {:g} fps", rate),
                                         "the file's rate is wrong: give the rate with " + spelled("fps", "RATE"));
      !st) {
    return std::move(st).error();
  }
  header_.frame_time = 1.0 / rate;

  take_.points = classify_points(labels, {}, {});
  std::vector<std::string> joint_names;
  for (std::size_t i = 0; i < take_.points.size(); ++i) {
    take_.joint_points.push_back(i);
    joint_names.push_back(take_.points[i].label);
  }
  for (Warning& w : unique_joint_names(joint_names, header_.file)) warnings_.push_back(std::move(w));
  std::string unit = "mm";
  if (const auto it = header.find("units"); it != header.end() && !it->second.text.empty()) {
    unit = std::string(it->second.text);
  } else {
    take_.notes.push_back("the header gives no Units; the positions are taken to be in mm");
  }
  skeleton_ = marker_skeleton(joint_names, unit);
  take_.notes.push_back(fmt::format("{} marker columns ({} named)", markers_, labels.size()));
  return {};
}

void TrcSource::finish() {
  ended_ = true;
  const SourceLocation file{header_.file, 0, 0};
  if (rows_with_more_ > 0) {
    warnings_.push_back({file, fmt::format("{} rows hold values past the {} markers the header declares; those values "
                                           "are not read",
                                           rows_with_more_, markers_)});
  }
  if (declared_rows_ && *declared_rows_ != rows_) {
    warnings_.push_back({file, fmt::format("the header's NumFrames is {} but the file has {} rows; the rows decide",
                                           *declared_rows_, rows_)});
  }
}

Result<bool> TrcSource::read_frame(std::span<double> out) {
  if (!selection_.empty()) row_.resize(3 * markers_);
  const std::span<double> values = selection_.empty() ? out : std::span<double>(row_);
  std::string_view line;
  if (ended_) return false;
  if (rows_ == 0) data_start_ = scanner_->offset();
  if (!next_line(line)) {
    finish();
    return false;
  }
  split_fields(line, fields_);
  double number = 0;
  for (std::size_t c = 0; c < 2; ++c) {
    if (c >= fields_.size() || parse_number(fields_[c].text, number) != NumberProblem::none) {
      const int column = c < fields_.size() ? fields_[c].column : static_cast<int>(line.size()) + 1;
      return error_at(column, fmt::format("a row starts with its frame number and time; this {} is '{}'",
                                          c == 0 ? "frame number" : "time",
                                          c < fields_.size() ? fields_[c].text : std::string_view()));
    }
  }
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t m = 0; m < markers_; ++m) {
    double xyz[3];
    int present = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const std::size_t c = 2 + 3 * m + a;
      xyz[a] = nan;
      if (c >= fields_.size() || fields_[c].text.empty() || is_nan_text(fields_[c].text)) continue;
      const NumberProblem problem = parse_number(fields_[c].text, xyz[a]);
      if (problem != NumberProblem::none) {
        return error_at(fields_[c].column, describe(problem, fields_[c].text));
      }
      ++present;
    }
    if (present != 0 && present != 3) {
      return error_at(fields_[std::min(fields_.size() - 1, 2 + 3 * m)].column,
                      fmt::format("marker {} has {} of its 3 coordinates", skeleton_.joints[m].name, present),
                      "a marker that is missing in a row leaves all three fields empty");
    }
    values[3 * m] = present ? xyz[0] : nan;
    values[3 * m + 1] = present ? xyz[1] : nan;
    values[3 * m + 2] = present ? xyz[2] : nan;
  }
  for (std::size_t c = 2 + 3 * markers_; c < fields_.size(); ++c) {
    if (!fields_[c].text.empty()) {
      ++rows_with_more_;
      break;
    }
  }
  ++rows_;
  for (std::size_t i = 0; i < selection_.size(); ++i) {
    std::copy_n(row_.begin() + 3 * selection_[i], 3, out.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  return true;
}

Result<std::unique_ptr<MarkerFrameSource>> TrcSource::open(std::unique_ptr<TextScanner> scanner,
                                                           const MarkerFileOptions& options) {
  auto source = std::unique_ptr<TrcSource>(new TrcSource());
  source->header_.file = scanner->name();
  source->header_.format = "trc";
  source->scanner_ = std::move(scanner);
  if (Status st = source->read_header(options); !st) return std::move(st).error();
  return std::unique_ptr<MarkerFrameSource>(std::move(source));
}

}  // namespace

bool sniff_trc(std::string_view head) {
  std::size_t start = head.starts_with("\xef\xbb\xbf") ? 3 : 0;
  return ascii_lower(head.substr(start, 12)) == "pathfiletype";
}

Result<std::unique_ptr<MarkerFrameSource>> open_trc(const std::string& path, const MarkerFileOptions& options) {
  Result<std::unique_ptr<TextScanner>> scanner = TextScanner::open_file(path);
  if (!scanner) return std::move(scanner).error();
  return TrcSource::open(std::move(scanner).value(), options);
}

Result<std::unique_ptr<MarkerFrameSource>> open_trc(std::unique_ptr<TextScanner> scanner,
                                                    const MarkerFileOptions& options) {
  return TrcSource::open(std::move(scanner), options);
}

}  // namespace keypose
