#include "keypose/readers/c3d_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "c3d_parameters.hpp"
#include "keypose/core/limits.hpp"
#include "keypose/core/setting_names.hpp"
#include "keypose/io/input_file.hpp"
#include "marker_labels.hpp"

namespace keypose {

namespace {

constexpr std::size_t block_bytes = 512;
constexpr std::size_t chunk_bytes = std::size_t{1} << 18;

/// The file's bytes, read where asked: a file (pread) or memory.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  [[nodiscard]] virtual std::uint64_t size() const = 0;
  /// Reads exactly `n` bytes at `offset` (the caller keeps within size()).
  virtual Status read(std::uint64_t offset, unsigned char* out, std::size_t n) = 0;
};

class FileBytes final : public ByteSource {
 public:
  FileBytes(int fd, std::uint64_t size, std::string name) : fd_(fd), size_(size), name_(std::move(name)) {}
  ~FileBytes() override { ::close(fd_); }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  [[nodiscard]] std::uint64_t size() const override { return size_; }
  Status read(std::uint64_t offset, unsigned char* out, std::size_t n) override {
    while (n > 0) {
      const ssize_t got = ::pread(fd_, out, n, static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        return make_error(ErrorKind::io, SourceLocation{name_, 0, 0},
                          fmt::format("cannot read at {}: {}", byte_offset(offset),
                                      got < 0 ? std::strerror(errno) : "the file ended early"),
                          "check the file is whole and can be read");
      }
      out += got;
      offset += static_cast<std::uint64_t>(got);
      n -= static_cast<std::size_t>(got);
    }
    return {};
  }

 private:
  int fd_;
  std::uint64_t size_;
  std::string name_;
};

class MemoryBytes final : public ByteSource {
 public:
  explicit MemoryBytes(std::string bytes) : bytes_(std::move(bytes)) {}
  [[nodiscard]] std::uint64_t size() const override { return bytes_.size(); }
  Status read(std::uint64_t offset, unsigned char* out, std::size_t n) override {
    std::memcpy(out, bytes_.data() + offset, n);
    return {};
  }

 private:
  std::string bytes_;
};

/// How one frame's 3D data is stored.
enum class Storage : std::uint8_t { int_little, int_big, float_little, float_big, float_dec };

std::int16_t load_int16(const unsigned char* p, bool big) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(big ? (p[0] << 8 | p[1]) : (p[1] << 8 | p[0])));
}

template <Storage S>
inline float load_float(const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (S == Storage::float_big) v = __builtin_bswap32(v);
  if constexpr (S == Storage::float_dec) return dec_float(v);
  return std::bit_cast<float>(v);
}

/// Converts the joints' points of one frame into x, y, z: NaN where the residual is negative,
/// and where the point is exactly at the origin (how older writers mark a missing one).
template <Storage S>
void convert_frame(const unsigned char* frame, std::span<const std::size_t> offsets, double scale, double* out) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t j = 0; j < offsets.size(); ++j, out += 3) {
    const unsigned char* p = frame + offsets[j];
    double x, y, z;
    bool missing;
    if constexpr (S == Storage::int_little || S == Storage::int_big) {
      constexpr bool big = S == Storage::int_big;
      x = load_int16(p, big) * scale, y = load_int16(p + 2, big) * scale, z = load_int16(p + 4, big) * scale;
      missing = load_int16(p + 6, big) < 0;
    } else {
      x = load_float<S>(p), y = load_float<S>(p + 4), z = load_float<S>(p + 8);
      missing = load_float<S>(p + 12) < 0;
    }
    missing = missing || (x == 0 && y == 0 && z == 0);
    out[0] = missing ? nan : x;
    out[1] = missing ? nan : y;
    out[2] = missing ? nan : z;
  }
}

class C3dSource final : public MarkerFrameSource {
 public:
  [[nodiscard]] const Skeleton& skeleton() const override { return skeleton_; }
  [[nodiscard]] const MotionHeader& header() const override { return header_; }
  [[nodiscard]] const MarkerTakeInfo& take() const override { return take_; }
  Warnings take_warnings() override { return std::exchange(warnings_, {}); }
  void select_joints(std::span<const int> joints) override {
    offsets_.clear();
    for (int j : joints) offsets_.push_back(point_offsets_[static_cast<std::size_t>(j)]);
  }
  [[nodiscard]] std::size_t values_per_frame() const override { return 3 * offsets_.size(); }
  /// Exact: the frame count is held to what the file's bytes hold (read_layout).
  [[nodiscard]] std::optional<std::size_t> frames_left_estimate() const override { return frame_count_ - next_; }

  Result<bool> read_frame(std::span<double> values) override {
    Result<std::size_t> got = read_frames(values, 1);
    if (!got) return std::move(got).error();
    return got.value() == 1;
  }

  Result<std::size_t> read_frames(std::span<double> values, std::size_t max_frames) override {
    const std::size_t channels = values_per_frame();
    std::size_t f = 0;
    while (f < max_frames && next_ < frame_count_) {
      if (next_ >= chunk_first_ + chunk_frames_) {
        const std::size_t frames = std::min(chunk_capacity_, frame_count_ - next_);
        chunk_.resize(frames * frame_bytes_);
        if (Status st = bytes_->read(data_offset_ + static_cast<std::uint64_t>(next_) * frame_bytes_, chunk_.data(),
                                     chunk_.size());
            !st)
          return std::move(st).error();
        chunk_first_ = next_;
        chunk_frames_ = frames;
      }
      const std::size_t n = std::min({max_frames - f, chunk_first_ + chunk_frames_ - next_});
      const unsigned char* frames = chunk_.data() + (next_ - chunk_first_) * frame_bytes_;
      double* out = values.data() + f * channels;
      switch (storage_) {
        case Storage::int_little: convert_frames<Storage::int_little>(frames, n, out); break;
        case Storage::int_big: convert_frames<Storage::int_big>(frames, n, out); break;
        case Storage::float_little: convert_frames<Storage::float_little>(frames, n, out); break;
        case Storage::float_big: convert_frames<Storage::float_big>(frames, n, out); break;
        case Storage::float_dec: convert_frames<Storage::float_dec>(frames, n, out); break;
      }
      f += n;
      next_ += n;
    }
    return f;
  }

  static Result<std::unique_ptr<MarkerFrameSource>> open(std::unique_ptr<ByteSource> bytes, const std::string& name,
                                                         const MarkerFileOptions& options);

 private:
  template <Storage S>
  void convert_frames(const unsigned char* frames, std::size_t n, double* out) const {
    const std::size_t channels = values_per_frame();
    for (std::size_t k = 0; k < n; ++k)
      convert_frame<S>(frames + k * frame_bytes_, offsets_, scale_, out + k * channels);
  }
  Status read_layout(const MarkerFileOptions& options);

  std::unique_ptr<ByteSource> bytes_;
  Skeleton skeleton_;
  MotionHeader header_;
  MarkerTakeInfo take_;
  Warnings warnings_;
  Storage storage_ = Storage::int_little;
  double scale_ = 1;
  std::uint64_t data_offset_ = 0;
  std::size_t frame_bytes_ = 0;
  std::size_t frame_count_ = 0;
  std::vector<std::size_t> point_offsets_;  ///< Byte offset in a frame of each joint's point.
  std::vector<std::size_t> offsets_;        ///< Those of the joints read (select_joints).
  std::vector<unsigned char> chunk_;
  std::size_t chunk_capacity_ = 1, chunk_first_ = 0, chunk_frames_ = 0, next_ = 0;
};

Error refuse(const std::string& file, std::string message, std::string hint = {}) {
  return make_error(ErrorKind::bad_input, SourceLocation{file, 0, 0}, std::move(message), std::move(hint));
}

std::string processor_name(C3dProcessor p) {
  switch (p) {
    case C3dProcessor::dec: return "DEC";
    case C3dProcessor::mips: return "MIPS";
    case C3dProcessor::intel: break;
  }
  return "Intel";
}

/// The strings of GROUP:NAME, NAME2, NAME3, ... (C3D's way past 255 labels), one after the other.
std::vector<std::string> string_list(const C3dParameters& parameters, std::string_view group, std::string_view name) {
  std::vector<std::string> out;
  for (int k = 1;; ++k) {
    const C3dParameter* p = parameters.find(group, k == 1 ? std::string(name) : fmt::format("{}{}", name, k));
    if (!p) break;
    for (std::string& s : p->strings()) out.push_back(std::move(s));
  }
  return out;
}

/// A 32-bit frame number from TRIAL's two 16-bit words (low word first).
std::optional<std::uint64_t> trial_field(const C3dParameters& parameters, std::string_view name,
                                         const C3dEncoding& encoding) {
  const C3dParameter* p = parameters.find("TRIAL", name);
  if (!p || p->type != 2) return std::nullopt;
  const std::vector<double> words = p->numbers(encoding);
  if (words.empty()) return std::nullopt;
  const auto word = [&](std::size_t i) {
    return i < words.size() ? static_cast<std::uint64_t>(static_cast<std::uint16_t>(static_cast<int>(words[i]))) : 0;
  };
  return word(0) | (word(1) << 16);
}

Result<std::unique_ptr<MarkerFrameSource>> C3dSource::open(std::unique_ptr<ByteSource> bytes, const std::string& name,
                                                           const MarkerFileOptions& options) {
  auto source = std::unique_ptr<C3dSource>(new C3dSource());
  source->bytes_ = std::move(bytes);
  source->header_.file = name;
  source->header_.format = "c3d";
  if (Status st = source->read_layout(options); !st) return std::move(st).error();
  return std::unique_ptr<MarkerFrameSource>(std::move(source));
}

Status C3dSource::read_layout(const MarkerFileOptions& options) {
  const std::string& file = header_.file;
  const std::uint64_t size = bytes_->size();
  if (size == 0) {
    return refuse(file, "the file is empty (0 bytes): a C3D file starts with a 512-byte header",
                  "is the file complete? Copy it again from where it was recorded");
  }
  if (size < block_bytes) {
    return refuse(file, fmt::format("the file ends at {}, inside the 512-byte header", byte_offset(size)),
                  "the file is truncated");
  }
  unsigned char head[block_bytes];
  if (Status st = bytes_->read(0, head, block_bytes); !st) return st;
  if (head[1] != 0x50) {
    return refuse(file,
                  fmt::format("not a C3D file: {} is 0x{:02x} where a C3D header has 0x50", byte_offset(1), head[1]),
                  "C3D files start with the parameter section's block number and the byte 0x50");
  }
  const std::size_t parameter_block = head[0];
  if (parameter_block < 2) {
    return refuse(file, fmt::format("{} (the parameter section's block) is {}: block 1 is the header", byte_offset(0),
                                    parameter_block));
  }
  const std::uint64_t parameter_offset = (parameter_block - 1) * block_bytes;
  if (parameter_offset + 4 > size) {
    return refuse(file,
                  fmt::format("the parameter section (block {}, {}) lies past the end of the file ({} bytes)",
                              parameter_block, byte_offset(parameter_offset), size),
                  "the file is truncated");
  }
  unsigned char parameter_head[4];
  if (Status st = bytes_->read(parameter_offset, parameter_head, 4); !st) return st;
  const unsigned processor = parameter_head[3];
  if (processor < 84 || processor > 86) {
    return refuse(file,
                  fmt::format("{} (the parameter section's fourth byte) says processor type {}; C3D knows 84 (Intel), "
                              "85 (DEC) and 86 (MIPS/SGI)",
                              byte_offset(parameter_offset + 3), processor),
                  "the file is damaged or not C3D");
  }
  const C3dEncoding encoding{static_cast<C3dProcessor>(processor)};
  const std::size_t header_points = encoding.uint16(head + 2);
  const std::size_t analog_values = encoding.uint16(head + 4);
  const std::size_t header_first = encoding.uint16(head + 6), header_last = encoding.uint16(head + 8);
  const double header_scale = encoding.float32(head + 12);
  std::size_t data_block = encoding.uint16(head + 16);
  const double header_rate = encoding.float32(head + 20);

  // The parameters: from their block to the 3D data (or as many blocks as declared).
  const std::uint64_t declared = std::uint64_t{parameter_head[2]} * block_bytes;
  const std::uint64_t data_guess = data_block >= 2 ? (data_block - 1) * block_bytes : 0;
  std::uint64_t parameter_end =
      data_guess > parameter_offset ? data_guess : parameter_offset + std::max<std::uint64_t>(declared, block_bytes);
  parameter_end = std::min(parameter_end, size);
  std::vector<unsigned char> section(parameter_end - parameter_offset);
  if (Status st = bytes_->read(parameter_offset, section.data(), section.size()); !st) return st;
  Result<C3dParameters> parsed = parse_c3d_parameters(section, parameter_offset, declared, encoding, file, warnings_);
  if (!parsed) return std::move(parsed).error();
  const C3dParameters& parameters = *parsed;
  const auto number = [&](std::string_view group, std::string_view name) -> std::optional<double> {
    const C3dParameter* p = parameters.find(group, name);
    return p ? p->number(encoding) : std::nullopt;
  };
  const auto warn = [&](std::string text) { warnings_.push_back({SourceLocation{file, 0, 0}, std::move(text)}); };

  // Where the 3D data start: the header says (c3d.org's sample08 moves the sections about).
  if (const std::optional<double> start = number("POINT", "DATA_START")) {
    const auto from_parameter = static_cast<std::size_t>(static_cast<std::uint16_t>(static_cast<int>(*start)));
    if (data_block < 2) {
      data_block = from_parameter;
    } else if (from_parameter != data_block) {
      warn(fmt::format("the header puts the 3D data at block {}, POINT:DATA_START at block {}; read from the header's",
                       data_block, from_parameter));
    }
  }
  if (data_block < 2)
    return refuse(file, "neither the header (at byte 16) nor POINT:DATA_START says where the 3D data start");
  data_offset_ = (data_block - 1) * block_bytes;
  if (data_offset_ < parameter_offset + 4) {
    return refuse(file, fmt::format("the header puts the 3D data at block {} ({}), before the parameters' end",
                                    data_block, byte_offset(data_offset_)));
  }
  if (const std::optional<double> used = number("POINT", "USED")) {
    const auto n = static_cast<std::size_t>(static_cast<std::uint16_t>(static_cast<int>(*used)));
    if (n != header_points) {
      warn(
          fmt::format("the header says {} points per frame, POINT:USED {}; read as the header says", header_points, n));
    }
  }

  // Frames: the header's 16-bit numbers, or TRIAL's 32-bit ones for takes past 65,535 frames.
  std::uint64_t first = header_first, last = header_last;
  const std::optional<std::uint64_t> trial_first = trial_field(parameters, "ACTUAL_START_FIELD", encoding);
  const std::optional<std::uint64_t> trial_last = trial_field(parameters, "ACTUAL_END_FIELD", encoding);
  if (trial_first && trial_last && *trial_first >= 1 && *trial_last >= *trial_first &&
      (*trial_first != first || *trial_last != last)) {
    if (header_last == 0xffff || header_last < header_first || *trial_last > 0xffff) {
      first = *trial_first;
      last = *trial_last;
    } else {
      warn(
          fmt::format("the header says frames {} to {}, TRIAL:ACTUAL_START_FIELD and END_FIELD {} to {}; read as "
                      "the header says",
                      header_first, header_last, *trial_first, *trial_last));
    }
  }
  std::uint64_t declared_frames = last >= first && first >= 1 ? last - first + 1 : 0;
  if (declared_frames == 0) {
    if (const std::optional<double> frames = number("POINT", "FRAMES")) {
      declared_frames = static_cast<std::uint16_t>(static_cast<int>(*frames));
      first = first >= 1 ? first : 1;
    }
  }

  // Storage: a negative scale means floats.
  double scale = header_scale;
  if (const std::optional<double> p = number("POINT", "SCALE");
      p && std::isfinite(*p) && std::isfinite(scale) && std::abs(*p - scale) > 1e-6 * std::abs(scale)) {
    warn(fmt::format("the header's scale factor is {:g}, POINT:SCALE {:g}; read with the header's", scale, *p));
  }
  if (!std::isfinite(scale)) {
    return refuse(file, fmt::format("the header's scale factor (at byte 12) is not a number"));
  }
  const bool floats = scale < 0;
  if (!floats && scale == 0) {
    return refuse(file, "the scale factor (at byte 12) is 0: every integer position would be 0");
  }
  scale_ = std::abs(scale);
  const bool big = encoding.big_endian();
  storage_ = floats ? (encoding.processor == C3dProcessor::dec ? Storage::float_dec
                                                               : (big ? Storage::float_big : Storage::float_little))
                    : (big ? Storage::int_big : Storage::int_little);
  const std::size_t word = floats ? 4 : 2;
  frame_bytes_ = (header_points * 4 + analog_values) * word;
  if (frame_bytes_ == 0)
    return refuse(file, "the header says a frame holds no 3D point and no analog value (bytes 2 to 5)");
  const std::uint64_t available = size > data_offset_ ? (size - data_offset_) / frame_bytes_ : 0;
  if (declared_frames > available) {
    const std::string what = fmt::format(
        "the file holds {} frames of 3D data from {} (frames of {} bytes: {} points, {} analog values) but declares {} "
        "(frames {} to {}): it ends at {}",
        available, byte_offset(data_offset_), frame_bytes_, header_points, analog_values, declared_frames, first,
        first + declared_frames - 1, byte_offset(size));
    if (!options.keep_complete_frames) {
      return refuse(file, what,
                    "the file is truncated; to read its complete frames pass " + spelled_on("keep_complete_frames"));
    }
    warn(what + "; its complete frames are read (" + spelled_on("keep_complete_frames") + ")");
    declared_frames = available;
  }
  frame_count_ = static_cast<std::size_t>(declared_frames);
  if (frame_count_ == 0) {
    return refuse(file, fmt::format("the file holds no frame of 3D data (the header at bytes 6 to 9: frames {} to {})",
                                    header_first, header_last));
  }
  chunk_capacity_ = std::max<std::size_t>(1, chunk_bytes / frame_bytes_);

  // The rate: --fps, else the header's, else POINT:RATE.
  double rate = header_rate;
  if (!(rate > 0) || !std::isfinite(rate)) rate = number("POINT", "RATE").value_or(0);
  if (options.fps) {
    header_.frame_rate_source = spelled("fps");
    if (rate > 0 && std::isfinite(rate) && std::abs(rate - *options.fps) > 1e-9 * rate) {
      warn(fmt::format("{} overrides the file's {:g} frames per second",
                       spelled("fps", fmt::format("{:g}", *options.fps)), rate));
    }
    rate = *options.fps;
  } else if (!(rate > 0) || !std::isfinite(rate) || rate > 1e6) {
    return refuse(file, fmt::format("the frame rate (the header at byte 20, POINT:RATE) is {:g}, not a rate", rate),
                  "give the rate with " + spelled("fps", "RATE"));
  } else {
    header_.frame_rate_source = "file";
  }
  if (Status st =
          options.fps
              ? check_frame_rate(rate, ErrorKind::bad_usage, {}, spelled("fps", fmt::format("{:g}", rate)),
                                 "give the rate the motion was recorded at, in frames per second")
              : check_frame_rate(rate, ErrorKind::bad_input, SourceLocation{file, 0, 0},
                                 fmt::format("the frame rate {:g} fps (the header at byte 20, POINT:RATE)", rate),
                                 "the file's rate is wrong: give the rate with " + spelled("fps", "RATE"));
      !st) {
    return std::move(st).error();
  }
  header_.frame_time = 1.0 / rate;
  header_.frame_time_in_file = header_rate > 0 && std::isfinite(header_rate) ? 1.0 / header_rate : 0;
  header_.declared_frames = frame_count_;
  header_.first_frame_number = static_cast<int>(std::min<std::uint64_t>(first, std::numeric_limits<int>::max()));
  take_.first_frame_time = (static_cast<double>(first) - 1.0) * header_.frame_time;

  // The points: labels, descriptions, what each is, whose subject.
  std::vector<std::string> labels = string_list(parameters, "POINT", "LABELS");
  std::vector<std::string> descriptions = string_list(parameters, "POINT", "DESCRIPTIONS");
  labels.resize(std::max(labels.size(), header_points));
  labels.resize(header_points);
  descriptions.resize(header_points);
  std::vector<std::pair<std::string, std::string>> output_lists;  // (POINT parameter, type)
  if (const C3dParameter* groups = parameters.find("POINT", "TYPE_GROUPS")) {
    const std::vector<std::string> names = groups->strings();
    for (std::size_t i = 0; i + 1 < names.size(); i += 2) output_lists.emplace_back(names[i], names[i + 1]);
  }
  if (output_lists.empty()) {
    output_lists = {{"ANGLES", "ANGLE"}, {"FORCES", "FORCE"},   {"MOMENTS", "MOMENT"},
                    {"POWERS", "POWER"}, {"SCALARS", "SCALAR"}, {"REACTIONS", "REACTION"}};
  }
  std::vector<LabelledOutput> outputs;
  for (const auto& [parameter, type] : output_lists) {
    for (std::string& label : string_list(parameters, "POINT", parameter)) outputs.push_back({std::move(label), type});
  }
  take_.points = classify_points(labels, descriptions, outputs);
  std::vector<std::string> joint_names;
  for (std::size_t i = 0; i < take_.points.size(); ++i) {
    if (take_.points[i].kind == PointKind::model_output) continue;
    take_.joint_points.push_back(i);
    point_offsets_.push_back(i * 4 * word);
    joint_names.push_back(take_.points[i].label);
  }
  for (Warning& w : unique_joint_names(joint_names, file)) warnings_.push_back(std::move(w));
  offsets_ = point_offsets_;
  std::string unit = string_list(parameters, "POINT", "UNITS").empty()
                         ? std::string()
                         : string_list(parameters, "POINT", "UNITS").front();
  if (unit.empty()) {
    unit = "mm";
    take_.notes.push_back("POINT:UNITS is missing; the positions are taken to be in mm");
  }
  skeleton_ = marker_skeleton(joint_names, unit);

  // The lab's events.
  if (const std::optional<double> used = number("EVENT", "USED"); used && *used > 0) {
    const auto n = static_cast<std::size_t>(static_cast<std::uint16_t>(static_cast<int>(*used)));
    const std::vector<std::string> event_labels = string_list(parameters, "EVENT", "LABELS");
    const std::vector<std::string> contexts = string_list(parameters, "EVENT", "CONTEXTS");
    const std::vector<std::string> subjects = string_list(parameters, "EVENT", "SUBJECTS");
    const std::vector<std::string> event_descriptions = string_list(parameters, "EVENT", "DESCRIPTIONS");
    const C3dParameter* times = parameters.find("EVENT", "TIMES");
    const std::vector<double> t = times ? times->numbers(encoding) : std::vector<double>();
    if (t.size() < 2 * n || event_labels.size() < n) {
      warn(fmt::format("the EVENT group lists {} events but holds {} labels and {} times; its events are not read", n,
                       event_labels.size(), t.size() / 2));
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const double time = 60.0 * t[2 * i] + t[2 * i + 1];
        if (!std::isfinite(time)) {
          warn(fmt::format("event {} ('{}') has a time that is not a number; it is left out", i + 1, event_labels[i]));
          continue;
        }
        take_.events.push_back({event_labels[i], i < contexts.size() ? contexts[i] : std::string(),
                                i < subjects.size() ? subjects[i] : std::string(),
                                i < event_descriptions.size() ? event_descriptions[i] : std::string(), time});
      }
    }
  }
  std::vector<std::string> system;
  for (const char* key : {"COMPANY", "SOFTWARE", "VERSION_LABEL"}) {
    for (const std::string& s : string_list(parameters, "MANUFACTURER", key)) {
      if (!s.empty() && std::find(system.begin(), system.end(), s) == system.end()) system.push_back(s);
    }
  }
  for (std::size_t i = 0; i < system.size(); ++i) {
    // "Vicon" then "Vicon Nexus": the company once.
    if (i + 1 < system.size() && system[i + 1].starts_with(system[i])) continue;
    take_.system += (take_.system.empty() ? "" : " ") + system[i];
  }
  take_.notes.push_back(fmt::format("{} processor, {} storage{}, {} points and {} analog values a frame from {}",
                                    processor_name(encoding.processor), floats ? "float" : "integer",
                                    floats ? std::string() : fmt::format(" (scale {:g})", scale_), header_points,
                                    analog_values, byte_offset(data_offset_)));
  return {};
}

}  // namespace

bool sniff_c3d(std::string_view head) {
  if (head.size() < block_bytes || static_cast<unsigned char>(head[1]) != 0x50) return false;
  const std::size_t parameters = (static_cast<unsigned char>(head[0]) - std::size_t{1}) * block_bytes;
  if (parameters < block_bytes) return false;
  if (parameters + 4 <= head.size()) {
    const auto processor = static_cast<unsigned char>(head[parameters + 3]);
    return processor >= 84 && processor <= 86;
  }
  // The parameters lie past what the sniffer sees: a header that is all text is no C3D.
  return std::any_of(head.begin(), head.begin() + block_bytes, [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return b < 0x09 || (b > 0x0d && b < 0x20) || b >= 0x7f;
  });
}

Result<std::unique_ptr<MarkerFrameSource>> open_c3d(const std::string& path, const MarkerFileOptions& options) {
  Result<int> opened = open_input_file(path, "the C3D file");
  if (!opened) return std::move(opened).error();
  const int fd = *opened;
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    return make_error(ErrorKind::io, SourceLocation{path, 0, 0}, std::string("cannot read: ") + std::strerror(error),
                      "check the file can be read");
  }
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
  return C3dSource::open(std::make_unique<FileBytes>(fd, static_cast<std::uint64_t>(st.st_size), path), path, options);
}

Result<std::unique_ptr<MarkerFrameSource>> open_c3d_bytes(std::string bytes, std::string name,
                                                          const MarkerFileOptions& options) {
  return C3dSource::open(std::make_unique<MemoryBytes>(std::move(bytes)), name, options);
}

}  // namespace keypose
