#include "keypose/readers/bvh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <unordered_map>

#include <fmt/format.h>

#include "keypose/core/file_names.hpp"
#include "keypose/core/limits.hpp"
#include "keypose/core/setting_names.hpp"
#include "keypose/readers/frame_rate.hpp"

namespace keypose {

namespace {

bool keyword_is(std::string_view token, std::string_view keyword) { return ascii_lower(token) == keyword; }

/// A joint as parsed, before a ROOT is chosen. Channels index the full frame.
struct ParsedJoint {
  std::string name;
  int parent = -1;
  int root = 0;  ///< Index of the ROOT hierarchy the joint belongs to.
  Vec3 offset;
  bool is_end = false;
  int first_channel = 0;
  int channel_count = 0;
  SourceLocation where;
};

class BvhSource final : public FrameSource {
 public:
  BvhSource(std::unique_ptr<TextScanner> scanner, BvhOptions options)
      : scanner_(std::move(scanner)), options_(std::move(options)) {}

  Status parse_header();

  const Skeleton& skeleton() const override { return skeleton_; }
  const MotionHeader& header() const override { return header_; }
  Result<bool> read_frame(std::span<double> values) override;
  Result<std::size_t> read_frames(std::span<double> values, std::size_t max_frames) override;
  std::optional<std::size_t> frames_left_estimate() const override {
    return scanner_->records_left(data_start_, frames_read_);
  }
  Warnings take_warnings() override { return std::move(warnings_); }

 private:
  Status parse_joint(int parent, int root, int depth, bool is_root);
  /// What a joint's line and brace make: its index in parsed_.
  [[gnu::noinline]] Result<int> open_joint(int parent, int root, int depth, bool is_root);
  enum class JointItem { closed, child, other };  ///< '}', a JOINT keyword, anything else read.
  struct JointItemsSeen {
    bool offset = false, channels = false;
  };
  /// Reads the next item inside joint `index`: its OFFSET, CHANNELS, an End Site, its '}' or a
  /// child's JOINT keyword (the child is for the caller to read).
  [[gnu::noinline]] Result<JointItem> next_joint_item(int index, int root, JointItemsSeen& seen);
  Status parse_end_site(int parent, int root);
  Status parse_offset(Vec3& offset);
  Status parse_channels(ParsedJoint& joint);
  Status parse_motion_header();
  /// `error`, said as the end of the file when the file ends right after it.
  Error ended_here(Error error);
  Status build_skeleton();
  void warn(SourceLocation where, std::string message) { warnings_.push_back({std::move(where), std::move(message)}); }

  std::unique_ptr<TextScanner> scanner_;
  BvhOptions options_;
  Skeleton skeleton_;
  MotionHeader header_;
  Warnings warnings_;

  std::vector<ParsedJoint> parsed_;
  std::vector<ChannelKind> channels_;
  std::vector<std::string> root_names_;
  bool warned_scale_ = false;

  std::size_t frames_read_ = 0;
  std::uint64_t data_start_ = 0;  ///< Where the first frame began (frames_left_estimate).
  bool warned_split_ = false;
  bool warned_shared_line_ = false;
  bool finished_ = false;
};

Status BvhSource::parse_header() {
  TextScanner& s = *scanner_;
  if (Status st = s.check_text_start(); !st) return st;
  s.skip_space();
  const std::string_view first = s.token(true);
  if (!keyword_is(first, "hierarchy")) {
    return s.error_at_token(
        fmt::format("expected 'HIERARCHY' at the start of a BVH file, found '{}'", std::string(first.substr(0, 40))),
        "is this a BVH file? Nothing may come before HIERARCHY");
  }
  for (;;) {
    s.skip_space();
    if (s.at_end()) {
      return s.error_here("the file ends before its MOTION section", "the file may be truncated");
    }
    const std::string_view t = s.token(true);
    if (keyword_is(t, "root")) {
      const int root = static_cast<int>(root_names_.size());
      root_names_.emplace_back();
      if (Status st = parse_joint(-1, root, 0, true); !st) return ended_here(std::move(st).error());
    } else if (keyword_is(t, "motion")) {
      break;
    } else {
      return s.error_at_token(fmt::format("expected ROOT or MOTION, found '{}'", std::string(t.substr(0, 40))),
                              t == "}" ? "there is one '}' too many above"
                                       : "a BVH hierarchy is ROOT joints with their braces, then MOTION");
    }
  }
  if (root_names_.empty())
    return s.error_at_token("the hierarchy has no ROOT joint", "a BVH hierarchy starts with 'ROOT name'");
  if (Status st = parse_motion_header(); !st) return ended_here(std::move(st).error());
  return build_skeleton();
}

Error BvhSource::ended_here(Error error) {
  // A file cut inside its header fails on whatever it was cut in ("unexpected 'JO'"); when
  // nothing follows the failure, that is what to say.
  TextScanner& s = *scanner_;
  if (s.overlong()) return error;  // it did not end: it was cut at a word too long
  s.skip_space();
  if (!s.at_end() || error.message.starts_with("the file ends")) return error;
  error.message = "the file ends here, in the middle of its header: " + error.message;
  error.hint = "the file is truncated (it stops before its motion data); get the whole file again";
  return error;
}

// The recursion over nested joints keeps only what it needs on the stack (the reading of a
// joint's line and of each item in it are functions of their own), so that the 1,000 levels
// allowed fit in a thread's stack whatever the build (AddressSanitizer's frames are large).
Result<int> BvhSource::open_joint(int parent, int root, int depth, bool is_root) {
  TextScanner& s = *scanner_;
  if (depth > max_hierarchy_depth) {
    return s.error_here(fmt::format("joints nest deeper than {} levels", max_hierarchy_depth),
                        "rigs nest fewer than 100 levels: is this a motion-capture skeleton?");
  }
  if (parsed_.size() >= max_joints) {
    return s.error_here(fmt::format("the hierarchy has more than {} joints", grouped(max_joints)),
                        "rigs have a few hundred joints at most: is this a motion-capture skeleton?");
  }
  s.skip_blanks();
  std::string name(s.rest_of_line());
  const SourceLocation where = s.token_location();
  if (s.overlong()) return *s.overlong();
  if (name.size() > max_name_bytes) {
    return make_error(ErrorKind::bad_input, where,
                      fmt::format("a joint name of {} bytes, more than the {} keypose reads", grouped(name.size()),
                                  grouped(max_name_bytes)),
                      "rigs name their joints in a few words: is this the right file?");
  }
  bool brace_on_line = false;
  if (!name.empty() && name.back() == '{') {
    name.pop_back();
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
    brace_on_line = true;
  }
  if (name.empty()) {
    return make_error(ErrorKind::bad_input, where, is_root ? "ROOT without a name" : "JOINT without a name",
                      "write the joint's name after the keyword, on its line");
  }
  for (const ParsedJoint& other : parsed_) {
    if (other.name == name) {
      return make_error(ErrorKind::bad_input, where,
                        fmt::format("joint name '{}' is used twice (first at line {})", name, other.where.line),
                        "every joint needs its own name");
    }
  }
  if (!brace_on_line) {
    s.skip_space();
    const std::string_view brace = s.token(true);
    if (brace != "{") {
      return s.error_at_token(
          fmt::format("expected '{{' after joint '{}', found '{}'", name, std::string(brace.substr(0, 40))),
          "a joint's OFFSET, CHANNELS and children go between braces");
    }
  }
  const int index = static_cast<int>(parsed_.size());
  parsed_.push_back({name, parent, root, {}, false, static_cast<int>(channels_.size()), 0, where});
  if (is_root) root_names_[root] = name;
  return index;
}

Result<BvhSource::JointItem> BvhSource::next_joint_item(int index, int root, JointItemsSeen& seen) {
  TextScanner& s = *scanner_;
  const std::string& name = parsed_[static_cast<std::size_t>(index)].name;
  s.skip_space();
  if (s.at_end()) {
    return s.error_here(fmt::format("the file ends inside joint '{}': a '}}' is missing", name),
                        "braces are unbalanced or the file is truncated");
  }
  const std::string_view t = s.token(true);
  const std::string key = ascii_lower(t);
  if (key == "}") return JointItem::closed;
  if (key == "offset") {
    if (seen.offset)
      return s.error_at_token(fmt::format("joint '{}' has a second OFFSET", name), "a joint has one OFFSET line");
    seen.offset = true;
    Vec3 offset;
    if (Status st = parse_offset(offset); !st) return std::move(st).error();
    parsed_[static_cast<std::size_t>(index)].offset = offset;
  } else if (key == "channels") {
    if (seen.channels)
      return s.error_at_token(fmt::format("joint '{}' has a second CHANNELS line", name),
                              "a joint has one CHANNELS line");
    if (parsed_.size() != static_cast<std::size_t>(index) + 1) {
      return s.error_at_token(fmt::format("CHANNELS of joint '{}' come after its children", name),
                              "put OFFSET and CHANNELS before the child joints");
    }
    seen.channels = true;
    if (Status st = parse_channels(parsed_[static_cast<std::size_t>(index)]); !st) return std::move(st).error();
  } else if (key == "joint") {
    return JointItem::child;
  } else if (key == "end") {
    if (Status st = parse_end_site(index, root); !st) return std::move(st).error();
  } else if (key == "root") {
    return s.error_at_token(fmt::format("ROOT inside joint '{}'", name), "a '}' is probably missing above");
  } else if (key == "motion") {
    return s.error_at_token(fmt::format("MOTION inside joint '{}': a '}}' is missing", name), "braces are unbalanced");
  } else {
    return s.error_at_token(fmt::format("unexpected '{}' in joint '{}'", std::string(t.substr(0, 40)), name),
                            "expected OFFSET, CHANNELS, JOINT, End Site or '}'");
  }
  return JointItem::other;
}

Status BvhSource::parse_joint(int parent, int root, int depth, bool is_root) {
  Result<int> opened = open_joint(parent, root, depth, is_root);
  if (!opened) return std::move(opened).error();
  const int index = *opened;
  JointItemsSeen seen;
  for (;;) {
    Result<JointItem> item = next_joint_item(index, root, seen);
    if (!item) return std::move(item).error();
    if (*item == JointItem::closed) break;
    if (*item == JointItem::child) {
      if (Status st = parse_joint(index, root, depth + 1, false); !st) return st;
    }
  }
  if (!seen.offset) {
    const ParsedJoint& joint = parsed_[static_cast<std::size_t>(index)];
    warn(joint.where, fmt::format("joint '{}' has no OFFSET; using 0 0 0", joint.name));
  }
  return {};
}

Status BvhSource::parse_end_site(int parent, int root) {
  TextScanner& s = *scanner_;
  const SourceLocation where = s.token_location();
  s.skip_blanks();
  // "End Site", optionally followed by a name; or "End NAME" (animation-toolkit's Mixamo
  // exports write `End LeftToeBase_End`): the word after End is then the point's name.
  std::string label;
  bool brace_on_line = false;
  if (s.at_line_end()) {
    return s.error_here("expected 'Site' or a name after 'End'",
                        s.at_end() ? "the file ends here: it is truncated"
                                   : "write 'End Site' (or 'End NAME') on its line, then its braces");
  }
  if (s.peek() == '{') {
    s.advance();
    brace_on_line = true;
  } else {
    const std::string_view site = s.token(true);
    if (keyword_is(site, "site")) {
      s.skip_blanks();
    } else {
      label = std::string(site);
    }
    label += std::string(s.rest_of_line());  // the (rest of the) optional name and/or '{'
    if (!label.empty() && label.back() == '{') {
      label.pop_back();
      brace_on_line = true;
    }
  }
  while (!label.empty() && (label.back() == ' ' || label.back() == '\t')) label.pop_back();
  if (!brace_on_line) {
    s.skip_space();
    const std::string_view brace = s.token(true);
    if (brace != "{")
      return s.error_at_token("expected '{' after End Site", "an End Site's OFFSET goes between braces");
  }
  std::string name = label.empty() ? parsed_[parent].name + "_End" : label;
  for (const ParsedJoint& other : parsed_) {
    if (other.name == name) {
      name = parsed_[parent].name + "_End";
      for (int k = 2; std::any_of(parsed_.begin(), parsed_.end(), [&](const ParsedJoint& j) { return j.name == name; });
           ++k) {
        name = parsed_[parent].name + "_End" + std::to_string(k);
      }
      break;
    }
  }
  ParsedJoint end{name, parent, root, {}, true, static_cast<int>(channels_.size()), 0, where};
  bool seen_offset = false;
  for (;;) {
    s.skip_space();
    if (s.at_end())
      return s.error_here("the file ends inside an End Site: a '}' is missing",
                          "braces are unbalanced or the file is truncated");
    const std::string_view t = s.token(true);
    const std::string key = ascii_lower(t);
    if (key == "}") break;
    if (key == "offset") {
      if (seen_offset) return s.error_at_token("End Site has a second OFFSET", "an End Site has one OFFSET line");
      seen_offset = true;
      if (Status st = parse_offset(end.offset); !st) return st;
    } else if (key == "channels") {
      return s.error_at_token(fmt::format("End Site of joint '{}' has CHANNELS", parsed_[parent].name),
                              "an End Site is a point without channels; make it a JOINT");
    } else if (key == "joint" || key == "end") {
      return s.error_at_token(fmt::format("End Site of joint '{}' has children", parsed_[parent].name),
                              "an End Site ends a chain; make it a JOINT");
    } else {
      return s.error_at_token(fmt::format("unexpected '{}' in an End Site", std::string(t.substr(0, 40))),
                              "expected OFFSET or '}'");
    }
  }
  parsed_.push_back(std::move(end));
  return {};
}

Status BvhSource::parse_offset(Vec3& offset) {
  TextScanner& s = *scanner_;
  double* out[3] = {&offset.x, &offset.y, &offset.z};
  for (double* v : out) {
    s.skip_blanks();
    if (s.at_line_end())
      return s.error_here("OFFSET needs three numbers on its line", "write OFFSET x y z on one line");
    const std::string_view t = s.token(true);
    if (const NumberProblem p = parse_number(t, *v); p != NumberProblem::none) {
      return s.error_at_token(describe(p, t), "OFFSET needs three numbers");
    }
  }
  s.skip_blanks();
  if (!s.at_line_end()) {
    const int c = s.peek();
    if (c != '{' && c != '}')
      return s.error_here("OFFSET has more than three numbers", "write OFFSET x y z on one line");
  }
  return {};
}

Status BvhSource::parse_channels(ParsedJoint& joint) {
  TextScanner& s = *scanner_;
  s.skip_blanks();
  const std::string_view count_token = s.token(true);
  const SourceLocation count_at = s.token_location();
  int count = -1;
  const auto [stop, ec] = std::from_chars(count_token.data(), count_token.data() + count_token.size(), count);
  if (ec != std::errc() || stop != count_token.data() + count_token.size() || count < 0 || count > 64) {
    return s.error_at_token(
        fmt::format("expected a channel count after CHANNELS, found '{}'", std::string(count_token.substr(0, 40))),
        "write CHANNELS N followed by the N channel names");
  }
  std::vector<ChannelKind> kinds;
  std::vector<std::string> seen;
  for (;;) {
    s.skip_blanks();
    if (s.at_line_end()) break;
    const std::string_view name = s.token(true);
    if (name == "{" || name == "}")
      return s.error_at_token("unexpected brace on a CHANNELS line", "put the brace on a line of its own");
    const std::string key = ascii_lower(name);
    ChannelKind kind;
    if (key == "xposition")
      kind = ChannelKind::x_position;
    else if (key == "yposition")
      kind = ChannelKind::y_position;
    else if (key == "zposition")
      kind = ChannelKind::z_position;
    else if (key == "xrotation")
      kind = ChannelKind::x_rotation;
    else if (key == "yrotation")
      kind = ChannelKind::y_rotation;
    else if (key == "zrotation")
      kind = ChannelKind::z_rotation;
    else if (key == "xscale" || key == "yscale" || key == "zscale") {
      kind = ChannelKind::ignored;
      if (!warned_scale_) {
        warn(s.token_location(),
             fmt::format("scale channel '{}' (joint '{}') is ignored", std::string(name), joint.name));
        warned_scale_ = true;
      }
    } else {
      return s.error_at_token(
          fmt::format("unknown channel '{}' in joint '{}'", std::string(name.substr(0, 40)), joint.name),
          "known channels: Xposition Yposition Zposition Xrotation Yrotation Zrotation");
    }
    for (const std::string& other : seen) {
      if (other == key) {
        return s.error_at_token(fmt::format("channel '{}' appears twice in joint '{}'", std::string(name), joint.name),
                                "list each channel once");
      }
    }
    seen.push_back(key);
    kinds.push_back(kind);
  }
  if (static_cast<int>(kinds.size()) != count) {
    return make_error(ErrorKind::bad_input, count_at,
                      fmt::format("CHANNELS {} of joint '{}' lists {} channel name{}", count, joint.name, kinds.size(),
                                  kinds.size() == 1 ? "" : "s"),
                      "the count must match the names on the line");
  }
  joint.first_channel = static_cast<int>(channels_.size());
  joint.channel_count = count;
  channels_.insert(channels_.end(), kinds.begin(), kinds.end());
  return {};
}

Status BvhSource::parse_motion_header() {
  TextScanner& s = *scanner_;
  header_.file = s.name();
  header_.format = "bvh";
  s.skip_space();
  std::string_view t = s.token(true);
  std::string key = ascii_lower(t);
  if (!key.starts_with("frames")) {
    return s.error_at_token(fmt::format("expected 'Frames:' after MOTION, found '{}'", std::string(t.substr(0, 40))),
                            "MOTION is followed by 'Frames: N' and 'Frame Time: T'");
  }
  std::string_view number = std::string_view(t).substr(6);
  if (number.starts_with(':')) number.remove_prefix(1);
  std::string number_text(number);
  if (number_text.empty()) {
    s.skip_blanks();
    if (s.peek() == ':') {
      s.advance();
      s.skip_blanks();
    }
    number_text = std::string(s.token(true));
  }
  long long frames = -1;
  const auto [stop, ec] = std::from_chars(number_text.data(), number_text.data() + number_text.size(), frames);
  if (ec != std::errc() || stop != number_text.data() + number_text.size() || frames < 0) {
    return s.error_at_token(
        fmt::format("expected a frame count after 'Frames:', found '{}'", number_text.substr(0, 40)),
        "write the number of frames as a whole number: 'Frames: 120'");
  }
  header_.declared_frames = static_cast<std::size_t>(frames);

  // "Frame Time: t". Missing is allowed only with the fps setting; then the next token is data.
  s.skip_space();
  std::optional<double> file_frame_time;
  SourceLocation time_at = s.location();
  if (s.peek() == 'F' || s.peek() == 'f') {
    const std::string_view frame_word = s.token(true);
    time_at = s.token_location();
    if (!keyword_is(frame_word, "frame")) {
      return s.error_at_token(fmt::format("expected 'Frame Time:', found '{}'", std::string(frame_word.substr(0, 40))),
                              "MOTION is followed by 'Frames: N' and 'Frame Time: T'");
    }
    s.skip_blanks();
    std::string time_word = ascii_lower(s.token(true));
    std::string value_text;
    if (time_word.starts_with("time")) {
      value_text = time_word.substr(4);
      if (value_text.starts_with(':')) value_text.erase(0, 1);
      if (value_text.empty()) {
        s.skip_blanks();
        if (s.peek() == ':') {
          s.advance();
          s.skip_blanks();
        }
        if (!s.at_line_end()) value_text = std::string(s.token(true));
      }
    } else {
      return s.error_at_token("expected 'Frame Time:'", "MOTION is followed by 'Frames: N' and 'Frame Time: T'");
    }
    if (value_text.empty()) {
      if (!options_.fps)
        return make_error(ErrorKind::bad_input, time_at, "'Frame Time:' has no value",
                          "give the frame rate with " + spelled("fps", "RATE"));
    } else {
      double ft = 0;
      if (const NumberProblem p = parse_number(value_text, ft); p != NumberProblem::none) {
        if (!options_.fps) {
          return s.error_at_token(describe(p, value_text), "give the frame rate with " + spelled("fps", "RATE"));
        }
      } else {
        file_frame_time = ft;
      }
    }
  } else if (!options_.fps) {
    return make_error(ErrorKind::bad_input, time_at, "the MOTION section has no 'Frame Time:' line",
                      "give the frame rate with " + spelled("fps", "RATE"));
  }
  Result<FrameRate> rate = resolve_frame_rate(file_frame_time, options_.fps, std::nullopt, "", time_at, warnings_);
  if (!rate) return std::move(rate).error();
  header_.frame_time = rate->frame_time;
  header_.frame_time_in_file = file_frame_time.value_or(0);
  header_.frame_rate_source = rate->source;
  return {};
}

Status BvhSource::build_skeleton() {
  int chosen = 0;
  if (root_names_.size() > 1) {
    std::string names;
    for (const std::string& n : root_names_) names += (names.empty() ? "" : ", ") + n;
    if (options_.root.empty()) {
      return make_error(ErrorKind::bad_input, parsed_.front().where,
                        fmt::format("the file has {} ROOT hierarchies ({})", root_names_.size(), names),
                        "pick one with " + spelled("root", "NAME"));
    }
    chosen = -1;
    for (std::size_t r = 0; r < root_names_.size(); ++r) {
      if (root_names_[r] == options_.root) chosen = static_cast<int>(r);
    }
    if (chosen < 0) {
      return make_error(ErrorKind::bad_usage, {},
                        fmt::format("{}: no such ROOT; the file has {}", spelled("root", options_.root), names),
                        fmt::format("give {} one of the names listed", spelled("root")));
    }
  } else if (!options_.root.empty() && options_.root != root_names_.front()) {
    return make_error(
        ErrorKind::bad_usage, {},
        fmt::format("{}: no such ROOT; the file has {}", spelled("root", options_.root), root_names_.front()),
        fmt::format("give {} the name listed, or leave it out", spelled("root")));
  }

  // Joints of other roots are dropped; their channels stay in the frame, ignored.
  std::vector<int> new_index(parsed_.size(), -1);
  skeleton_.channels = channels_;
  for (std::size_t i = 0; i < parsed_.size(); ++i) {
    const ParsedJoint& p = parsed_[i];
    if (p.root != chosen) {
      for (int c = 0; c < p.channel_count; ++c) skeleton_.channels[p.first_channel + c] = ChannelKind::ignored;
      continue;
    }
    new_index[i] = static_cast<int>(skeleton_.joints.size());
    Joint joint;
    joint.name = p.name;
    joint.parent = p.parent >= 0 ? new_index[p.parent] : -1;
    joint.offset = p.offset;
    joint.is_end_point = p.is_end;
    joint.first_channel = p.first_channel;
    joint.channel_count = p.channel_count;
    joint.declared_at = p.where;
    skeleton_.joints.push_back(std::move(joint));
  }
  skeleton_.position_mode = options_.position_mode;
  skeleton_.angle_to_radians = degrees_to_radians;
  skeleton_.length_unit = "file units";
  return validate(skeleton_);
}

Result<bool> BvhSource::read_frame(std::span<double> values) {
  if (finished_) return false;
  TextScanner& s = *scanner_;
  const std::size_t count = channels_.size();
  if (count == 0) {
    // Nothing to read per frame: the header's count is all there is.
    if (frames_read_ < header_.declared_frames.value_or(0)) {
      ++frames_read_;
      return true;
    }
    finished_ = true;
    return false;
  }
  for (std::size_t c = 0; c < count; ++c) {
    int breaks = 0;
    double v = 0;
    const NumberProblem p = s.next_number(v, breaks);
    if (p == NumberProblem::end_of_input) {
      finished_ = true;
      if (s.overlong()) return *s.overlong();
      if (c == 0) {
        if (header_.declared_frames && *header_.declared_frames != frames_read_) {
          warn(s.location(), fmt::format("'Frames: {}' but the file holds {} frames; using {}",
                                         *header_.declared_frames, frames_read_, frames_read_));
        }
        return false;
      }
      const std::string what =
          fmt::format("the last frame (frame {}) has only {} of its {} values", frames_read_ + 1, c, count);
      if (options_.keep_complete_frames) {
        warn(s.location(), what + fmt::format("; it is dropped, {} complete frames kept", frames_read_));
        return false;
      }
      return s.error_here(
          what, "the file is truncated; to use its complete frames pass " + spelled_on("keep_complete_frames"));
    }
    if (p != NumberProblem::none) {
      return s.error_at_token(fmt::format("{} (frame {}, value {} of {})", describe(p, s.last_number_token()),
                                          frames_read_ + 1, c + 1, count),
                              "each value of a frame is a plain number (1.5, -2, 3e-05)");
    }
    if (c == 0) {
      if (breaks == 0 && frames_read_ > 0 && !warned_shared_line_) {
        warn(s.token_location(),
             fmt::format("frame {} starts on the line where frame {} ends", frames_read_ + 1, frames_read_));
        warned_shared_line_ = true;
      }
    } else if (breaks > 0 && !warned_split_) {
      warn(s.token_location(), fmt::format("frame {} is split over several lines", frames_read_ + 1));
      warned_split_ = true;
    }
    values[c] = v;
  }
  ++frames_read_;
  return true;
}

Result<std::size_t> BvhSource::read_frames(std::span<double> values, std::size_t max_frames) {
  if (frames_read_ == 0) data_start_ = scanner_->offset();
  const std::size_t count = channels_.size();
  if (count == 0) return FrameSource::read_frames(values, max_frames);
  // A frame alone on its line, of plain numbers, is taken in one go; anything else (the end,
  // a frame split or shared with another, a number of another form, the end of the buffer)
  // goes through read_frame, which reads it, warns and fails as it always does.
  TextScanner& s = *scanner_;
  std::size_t f = 0;
  while (f < max_frames) {
    const std::span<double> row = values.subspan(f * count, count);
    if (!finished_ && s.numbers_on_next_line(row)) {
      ++frames_read_;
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

Result<std::unique_ptr<FrameSource>> open_bvh(std::unique_ptr<TextScanner> scanner, const BvhOptions& options) {
  auto source = std::make_unique<BvhSource>(std::move(scanner), options);
  if (Status st = source->parse_header(); !st) return std::move(st).error();
  return std::unique_ptr<FrameSource>(std::move(source));
}

Result<std::unique_ptr<FrameSource>> open_bvh(const std::string& path, const BvhOptions& options) {
  Result<std::unique_ptr<TextScanner>> scanner = TextScanner::open_file(path);
  if (!scanner) return std::move(scanner).error();
  return open_bvh(std::move(scanner).value(), options);
}

}  // namespace keypose
