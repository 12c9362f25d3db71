// A motion as a stream of frames, so that big files are read with flat memory.
// Readers implement it; the pipeline and Motion consume it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "keypose/core/error.hpp"
#include "keypose/core/skeleton.hpp"

namespace keypose {

/// One of the motions ("takes", animations) of a file that holds several (FBX, glTF).
struct MotionTake {
  std::string name;  ///< As in the file; may be empty.
  double duration_seconds = 0;
  std::size_t frame_count = 0;  ///< At `fps`.
  double fps = 0;               ///< The rate it is read at without --fps.
  std::string problem;          ///< Why it cannot be read; empty when it can.
};

/// A node of a scene file (FBX, glTF) that is not part of the body and was left out of the
/// skeleton: a camera, a light, a helper such as 3ds Max's footsteps, a reference root.
struct LeftOutNode {
  std::string name;
  std::string reason;  ///< Why, in words: "a camera (by its name)".
};

/// What is known about a motion before its frames are read.
struct MotionHeader {
  std::string file;               ///< Motion file path as given.
  std::string skeleton_file;      ///< ASF path for AMC motions; empty for BVH.
  std::string format;             ///< The format's name in readers/motion_formats.hpp: "bvh", "asf/amc", "fbx", "gltf".
  double frame_time = 0;          ///< Seconds per frame used for all times.
  double frame_time_in_file = 0;  ///< As written in the file (BVH), 0 when the file has none (AMC).
  std::string frame_rate_source;  ///< "file", "--fps" or "default (CMU 120 fps)".
  std::optional<std::size_t> declared_frames;  ///< BVH `Frames:`; only a capped hint for reservations.
  int first_frame_number = 0;                  ///< Number the file gives its first frame (AMC counts from 1).
  std::vector<MotionTake> takes;               ///< Every take of a file that holds several; empty for BVH and AMC.
  std::size_t take = 0;                        ///< Which of `takes` this motion is.
  std::vector<LeftOutNode> left_out_nodes;     ///< Nodes of the file that are not bones (scene files).
  /// The files as they were when read (size in bytes, modification time as UTC ISO 8601 with
  /// nanoseconds), recorded in outputs so that a batch's --resume can tell a changed input;
  /// set by app::load_motion, 0 and empty otherwise.
  std::uint64_t file_bytes = 0;
  std::string file_modified;
  std::uint64_t skeleton_file_bytes = 0;
  std::string skeleton_file_modified;

  [[nodiscard]] double fps() const { return frame_time > 0 ? 1.0 / frame_time : 0; }
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;

  [[nodiscard]] virtual const Skeleton& skeleton() const = 0;
  [[nodiscard]] virtual const MotionHeader& header() const = 0;

  /// Reads the next frame's channel values (skeleton().channel_count() of them, in file units:
  /// degrees or radians as the skeleton says). Returns false at the clean end of the data.
  virtual Result<bool> read_frame(std::span<double> values) = 0;

  /// The values of one frame: skeleton().channel_count(), or fewer for a source told to read
  /// only some joints (MarkerFrameSource::select_joints).
  [[nodiscard]] virtual std::size_t values_per_frame() const { return skeleton().channel_count(); }

  /// The joints [0, n) whose positions must be finite in every analysed frame; those after
  /// may be missing (NaN) in a frame: a marker file's markers kept as joints.
  [[nodiscard]] virtual std::size_t always_present_joints() const { return skeleton().joints.size(); }

  /// Reads up to `max_frames` frames into `values` (max_frames x values_per_frame(), frame
  /// after frame), as read_frame() would one by one; returns how many were read (fewer only at
  /// the end of the data). A reader may override it to read a block faster.
  virtual Result<std::size_t> read_frames(std::span<double> values, std::size_t max_frames) {
    const std::size_t n = values_per_frame();
    std::size_t f = 0;
    for (; f < max_frames; ++f) {
      Result<bool> more = read_frame(values.subspan(f * n, n));
      if (!more) return std::move(more).error();
      if (!more.value()) break;
    }
    return f;
  }

  /// How many frames are still to read, estimated from what is left of the file: a hint for
  /// reserving memory (it may be wrong either way), or nullopt.
  [[nodiscard]] virtual std::optional<std::size_t> frames_left_estimate() const { return std::nullopt; }

  /// Warnings gathered so far (header and frames read); the source keeps no copy.
  virtual Warnings take_warnings() = 0;
};

}  // namespace keypose
