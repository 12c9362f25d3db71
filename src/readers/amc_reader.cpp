#include <charconv>
#include <filesystem>
#include <unordered_map>

#include <fmt/format.h>

#include "keypose/core/file_names.hpp"
#include "keypose/core/setting_names.hpp"
#include "keypose/readers/asf_amc_reader.hpp"
#include "keypose/readers/frame_rate.hpp"

namespace keypose {

namespace {

bool parse_frame_number(std::string_view token, long long& number) {
  if (token.empty() || token.front() < '0' || token.front() > '9') return false;
  const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), number);
  return ec == std::errc() && stop == token.data() + token.size();
}

class AmcSource final : public FrameSource {
 public:
  AmcSource(std::unique_ptr<TextScanner> scanner, AsfSkeleton asf, AmcOptions options)
      : scanner_(std::move(scanner)), asf_(std::move(asf)), options_(options) {}

  Status parse_header();
  const Skeleton& skeleton() const override { return asf_.skeleton; }
  const MotionHeader& header() const override { return header_; }
  Result<bool> read_frame(std::span<double> values) override;
  Result<std::size_t> read_frames(std::span<double> values, std::size_t max_frames) override;
  std::optional<std::size_t> frames_left_estimate() const override {
    return scanner_->records_left(data_start_, frames_read_);
  }
  Warnings take_warnings() override { return std::move(warnings_); }

 private:
  struct Bone {
    std::string name;
    int first_channel = 0;
    int count = 0;
  };
  int find_bone(std::string_view name);
  /// Only white space is left: the frame being read is the file's cut end.
  [[nodiscard]] bool only_space_left();
  /// The file ends inside frame `number` (`detail` says where): an error, or with
  /// keep_complete_frames a warning and the end of the data.
  Result<bool> ends_inside_frame(long long number, const std::string& detail);
  bool fast_frame(std::span<double> values);
  [[nodiscard]] SourceLocation pending_where() const { return {scanner_->name(), pending_line_, pending_column_}; }

  std::unique_ptr<TextScanner> scanner_;
  AsfSkeleton asf_;
  AmcOptions options_;
  MotionHeader header_;
  Warnings warnings_;

  std::vector<Bone> bones_;
  std::unordered_map<std::string, int> by_name_;
  std::vector<double> channel_scale_;      ///< Translations from file units to inches.
  std::vector<double> divisors_;           ///< fast_frame's divisors of the frame's values, channel by channel.
  std::vector<int> previous_order_;        ///< Bone order of the last frame: a cheap first guess.
  std::vector<int> frame_channels_;        ///< The channel of each number of a frame in that order.
  std::vector<const char*> frame_starts_;  ///< fast_frame's numbers, where they start.
  std::vector<double> frame_numbers_, frame_divisors_;  ///< And their values, undivided.
  std::vector<int> current_order_;
  std::vector<char> seen_;
  std::optional<long long> pending_number_;
  int pending_line_ = 0, pending_column_ = 0;  ///< Where the pending frame number is.
  bool previous_order_complete_ = false;       ///< The last frame named every bone that has dofs.
  long long last_number_ = 0;
  std::size_t frames_read_ = 0;
  std::uint64_t data_start_ = 0;  ///< Where the first frame began (frames_left_estimate).
  bool warned_gap_ = false;
  bool warned_missing_ = false;
};

Status AmcSource::parse_header() {
  TextScanner& s = *scanner_;
  if (Status st = s.check_text_start(); !st) return st;
  header_.file = s.name();
  header_.skeleton_file = asf_.file;
  header_.format = "asf/amc";

  Skeleton& sk = asf_.skeleton;
  const double scale = 1.0 / asf_.length_unit;
  channel_scale_.assign(sk.channel_count(), 1.0);
  divisors_.assign(sk.channel_count(), 1.0);
  for (std::size_t c = 0; c < sk.channel_count(); ++c) {
    if (is_position(sk.channels[c])) channel_scale_[c] = scale;
  }
  for (const Joint& j : sk.joints) {
    if (j.is_end_point) continue;
    by_name_.emplace(j.name, static_cast<int>(bones_.size()));
    by_name_.emplace(ascii_lower(j.name), static_cast<int>(bones_.size()));
    bones_.push_back({j.name, j.first_channel, j.channel_count});
  }
  seen_.assign(bones_.size(), 0);

  std::optional<bool> amc_degrees;
  for (;;) {
    s.skip_space();
    const int c = s.peek();
    if (c < 0) break;
    if (c == '#') {
      s.skip_line();
      continue;
    }
    const std::string_view t = s.token();
    if (t.starts_with(':')) {
      const std::string key = ascii_lower(t);
      if (key == ":degrees")
        amc_degrees = true;
      else if (key == ":radians")
        amc_degrees = false;
      else if (key != ":fully-specified")
        warnings_.push_back({s.token_location(), fmt::format("unknown AMC keyword '{}' ignored", std::string(t))});
      continue;
    }
    long long number = 0;
    if (!parse_frame_number(t, number)) {
      return s.error_at_token(fmt::format("expected a frame number, found '{}'", std::string(t.substr(0, 40))),
                              "is this an AMC file?");
    }
    pending_number_ = number;
    pending_line_ = s.token_line();
    pending_column_ = s.token_column();
    break;
  }
  if (s.overlong()) return *s.overlong();
  if (amc_degrees && *amc_degrees != asf_.degrees) {
    warnings_.push_back({SourceLocation{s.name(), 0, 0},
                         fmt::format("the AMC says {} but the ASF says {}; using the AMC's",
                                     *amc_degrees ? ":DEGREES" : ":RADIANS", asf_.degrees ? "deg" : "rad")});
    sk.angle_to_radians = *amc_degrees ? degrees_to_radians : 1.0;
  }
  header_.first_frame_number = pending_number_ ? static_cast<int>(*pending_number_) : 1;

  Result<FrameRate> rate = resolve_frame_rate(std::nullopt, options_.fps, amc_default_fps, "AMC default, CMU's 120 fps",
                                              SourceLocation{s.name(), 0, 0}, warnings_);
  if (!rate) return std::move(rate).error();
  header_.frame_time = rate->frame_time;
  header_.frame_rate_source = rate->source;
  if (!options_.fps) {
    // CMU's catalogue lists a few subjects at 60 fps; their AMC files cannot say so.
    const std::string stem = std::filesystem::path(s.name()).stem().string();
    if (stem.starts_with("93_") || stem.starts_with("79_")) {
      warnings_.push_back({SourceLocation{s.name(), 0, 0},
                           fmt::format("no frame rate given: using 120 fps, but CMU lists subject {} at 60 fps; "
                                       "pass {} if this is CMU data",
                                       stem.substr(0, 2), spelled("fps", "60"))});
    }
  }
  return {};
}

int AmcSource::find_bone(std::string_view name) {
  const std::size_t k = current_order_.size();
  if (k < previous_order_.size() && bones_[previous_order_[k]].name == name) return previous_order_[k];
  auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) it = by_name_.find(ascii_lower(name));
  return it == by_name_.end() ? -1 : it->second;
}

bool AmcSource::only_space_left() {
  TextScanner& s = *scanner_;
  const TextScanner::Mark here = s.mark();
  s.skip_space();
  const bool end = s.at_end();
  s.restore(here);
  return end;
}

Result<bool> AmcSource::ends_inside_frame(long long number, const std::string& detail) {
  TextScanner& s = *scanner_;
  const std::string what = fmt::format("the file ends inside frame {} ({})", number, detail);
  pending_number_.reset();
  if (options_.keep_complete_frames) {
    warnings_.push_back({s.location(), what + fmt::format("; it is dropped, {} complete frames kept", frames_read_)});
    return false;
  }
  return s.error_here(what,
                      "the file is truncated; to use its complete frames pass " + spelled_on("keep_complete_frames"));
}

Result<bool> AmcSource::read_frame(std::span<double> values) {
  if (!pending_number_) return false;
  TextScanner& s = *scanner_;
  const long long number = *pending_number_;
  if (frames_read_ > 0) {
    if (number <= last_number_) {
      return make_error(
          ErrorKind::bad_input, pending_where(),
          fmt::format("frame number {} follows frame {}: frame numbers must increase", number, last_number_),
          "the frames may be out of order or the file spliced from two; number them in order");
    }
    if (number != last_number_ + 1 && !warned_gap_) {
      warnings_.push_back({pending_where(), fmt::format("frames {} to {} are missing; frames are used in file order",
                                                        last_number_ + 1, number - 1)});
      warned_gap_ = true;
    }
  }
  last_number_ = number;
  pending_number_.reset();
  std::fill(values.begin(), values.end(), 0.0);
  std::fill(seen_.begin(), seen_.end(), 0);
  current_order_.clear();

  for (;;) {
    s.skip_space();
    if (s.at_end()) break;
    const std::string_view name = s.token();
    long long next = 0;
    if (parse_frame_number(name, next)) {
      pending_number_ = next;
      pending_line_ = s.token_line();
      pending_column_ = s.token_column();
      break;
    }
    if (s.overlong()) return *s.overlong();
    const int b = find_bone(name);
    if (b < 0 && only_space_left()) {
      return ends_inside_frame(number,
                               fmt::format("at '{}', the start of a bone's line", std::string(name.substr(0, 40))));
    }
    if (b < 0) {
      return s.error_at_token(fmt::format("frame {} names bone '{}', which {} does not define", number,
                                          std::string(name.substr(0, 40)), asf_.file),
                              "is this the right ASF file for this AMC?");
    }
    if (seen_[b]) {
      return s.error_at_token(fmt::format("bone '{}' appears twice in frame {}", bones_[b].name, number),
                              "each bone has one line per frame: the file may be damaged");
    }
    seen_[b] = 1;
    current_order_.push_back(b);
    const Bone& bone = bones_[b];
    for (int k = 0; k < bone.count; ++k) {
      double v = 0;
      NumberProblem p = NumberProblem::none;
      if (!s.next_number_on_line(v, p)) {
        if (only_space_left()) {
          return ends_inside_frame(number, fmt::format("bone '{}' has {} of its {} value{}", bone.name, k, bone.count,
                                                       bone.count == 1 ? "" : "s"));
        }
        return s.error_here(fmt::format("bone '{}' has {} value{} in frame {}, but its dof line in the ASF lists {}",
                                        bone.name, k, k == 1 ? "" : "s", number, bone.count),
                            "is this the right ASF file for this AMC?");
      }
      if (p != NumberProblem::none) {
        return s.error_at_token(
            fmt::format("{} (bone '{}', frame {})", describe(p, s.last_number_token()), bone.name, number),
            "each value of an AMC frame is a plain number");
      }
      const int channel = bone.first_channel + k;
      values[channel] = v * channel_scale_[channel];
    }
    s.skip_blanks();
    if (!s.at_line_end()) {
      return s.error_here(fmt::format("bone '{}' has more than the {} value{} its dof line in the ASF lists (frame {})",
                                      bone.name, bone.count, bone.count == 1 ? "" : "s", number),
                          "is this the right ASF file for this AMC?");
    }
  }
  if (s.overlong()) return *s.overlong();
  if (frames_read_ > 0 && previous_order_complete_ && s.at_end()) {
    // The frames before named every bone: a last frame without some is cut short.
    for (std::size_t b = 0; b < bones_.size(); ++b) {
      if (!seen_[b] && bones_[b].count > 0) {
        const std::size_t lines = current_order_.size();
        return ends_inside_frame(
            number, fmt::format("it has {} of the {} bone lines of the frame before; no line for '{}'", lines,
                                previous_order_.size(), bones_[b].name));
      }
    }
  }
  if (!warned_missing_) {
    for (std::size_t b = 0; b < bones_.size(); ++b) {
      if (!seen_[b] && bones_[b].count > 0) {
        warnings_.push_back({s.location(), fmt::format("frame {} has no line for bone '{}'; its values are taken as 0",
                                                       number, bones_[b].name)});
        warned_missing_ = true;
        break;
      }
    }
  }
  previous_order_.swap(current_order_);
  frame_channels_.clear();
  for (const int b : previous_order_) {
    const Bone& bone = bones_[static_cast<std::size_t>(b)];
    for (int c = 0; c < bone.count; ++c) frame_channels_.push_back(bone.first_channel + c);
  }
  previous_order_complete_ = true;
  for (std::size_t b = 0; b < bones_.size(); ++b) {
    if (!seen_[b] && bones_[b].count > 0) previous_order_complete_ = false;
  }
  ++frames_read_;
  return true;
}

bool AmcSource::fast_frame(std::span<double> values) {
  // The frame read_frame would read without a word to say: the next number in sequence, the
  // bones of the last frame in its order and by its names, each alone on its line with its
  // dof count of plain numbers, then the next frame number alone on its line. Anything else
  // (a gap, another order, the end of the file or of the buffer) gives up and rewinds.
  if (!pending_number_ || !previous_order_complete_ || (frames_read_ > 0 && *pending_number_ != last_number_ + 1)) {
    return false;
  }
  TextScanner& s = *scanner_;
  const TextScanner::Mark start = s.mark();
  // The lines first (each bone's name and its count of tokens), then every number of the frame
  // at once, in the order of the lines: frame_channels_ says whose each is.
  frame_starts_.clear();
  for (const int b : previous_order_) {
    const Bone& bone = bones_[static_cast<std::size_t>(b)];
    if (!s.word_and_number_starts_on_next_line(bone.name, static_cast<std::size_t>(bone.count), frame_starts_)) {
      s.restore(start);
      return false;
    }
  }
  const std::span<const int> channels(frame_channels_.data(), frame_starts_.size());
  frame_numbers_.resize(frame_starts_.size());
  frame_divisors_.resize(frame_starts_.size());
  if (!s.numbers_at(frame_starts_, frame_numbers_, frame_divisors_)) {
    s.restore(start);
    return false;
  }
  std::fill(values.begin(), values.end(), 0.0);
  std::fill(divisors_.begin(), divisors_.end(), 1.0);
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const auto c = static_cast<std::size_t>(channels[k]);
    values[c] = frame_numbers_[k];
    divisors_[c] = frame_divisors_[k];
  }
  // The frame's divisions and unit scales at once (a channel no line gave stays 0 / 1 * scale = 0).
  divide_each(values, divisors_);
  for (std::size_t c = 0; c < values.size(); ++c) values[c] = values[c] * channel_scale_[c];
  long long next = 0;
  if (!s.whole_number_on_next_line(next)) {
    s.restore(start);
    return false;
  }
  last_number_ = *pending_number_;
  pending_number_ = next;
  pending_line_ = s.token_line();
  pending_column_ = s.token_column();
  ++frames_read_;
  return true;
}

Result<std::size_t> AmcSource::read_frames(std::span<double> values, std::size_t max_frames) {
  if (frames_read_ == 0) data_start_ = scanner_->offset();
  const std::size_t count = asf_.skeleton.channel_count();
  std::size_t f = 0;
  while (f < max_frames) {
    const std::span<double> row = values.subspan(f * count, count);
    if (fast_frame(row)) {
      ++f;
      continue;
    }
    Result<bool> more = read_frame(row);
    if (!more) return std::move(more).error();
    if (!more.value()) break;
    ++f;
  }
  return f;
}

}  // namespace

Result<std::unique_ptr<FrameSource>> open_amc(std::unique_ptr<TextScanner> scanner, AsfSkeleton skeleton,
                                              const AmcOptions& options) {
  auto source = std::make_unique<AmcSource>(std::move(scanner), std::move(skeleton), options);
  if (Status st = source->parse_header(); !st) return std::move(st).error();
  return std::unique_ptr<FrameSource>(std::move(source));
}

Result<std::unique_ptr<FrameSource>> open_amc(const std::string& amc_path, AsfSkeleton skeleton,
                                              const AmcOptions& options) {
  Result<std::unique_ptr<TextScanner>> scanner = TextScanner::open_file(amc_path);
  if (!scanner) return std::move(scanner).error();
  return open_amc(std::move(scanner).value(), std::move(skeleton), options);
}

}  // namespace keypose
