#include "keypose/readers/motion_file.hpp"
#include "ascii_case.hpp"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace keypose {

namespace fs = std::filesystem;

namespace {

using readers_detail::ascii_lower;

}  // namespace

MotionFormat detect_motion_format_by_name(const std::string& path) {
  const std::string ext = ascii_lower(fs::path(path).extension().string());
  if (ext == ".bvh") return MotionFormat::bvh;
  if (ext == ".amc") return MotionFormat::amc;
  if (ext == ".asf") return MotionFormat::asf;
  return MotionFormat::unknown;
}

MotionFormat detect_motion_format(const std::string& path) {
  if (const MotionFormat by_name = detect_motion_format_by_name(path); by_name != MotionFormat::unknown) return by_name;
  std::ifstream in(path, std::ios::binary);
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::string h = ascii_lower(head);
  const std::size_t start = h.find_first_not_of(" \t\r\n\xef\xbb\xbf");
  if (start != std::string::npos && h.compare(start, 9, "hierarchy") == 0) return MotionFormat::bvh;
  if (h.find(":fully-specified") != std::string::npos || h.find("#!oml") != std::string::npos) return MotionFormat::amc;
  if (h.find(":bonedata") != std::string::npos || h.find(":version") != std::string::npos) return MotionFormat::asf;
  return MotionFormat::unknown;
}

std::optional<std::string> find_asf_for_amc(const std::string& amc_path) {
  const fs::path amc(amc_path);
  const std::string stem = amc.stem().string();
  const std::size_t underscore = stem.find('_');
  const fs::path folder = amc.parent_path();
  std::error_code ec;
  if (underscore != std::string::npos) {
    const std::string subject = stem.substr(0, underscore);
    for (const fs::path& dir : {folder, folder.parent_path()}) {
      for (const std::string& name : {subject + ".asf", subject + ".ASF"}) {
        const fs::path candidate = dir.empty() ? fs::path(name) : dir / name;
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
      }
    }
  }
  std::optional<std::string> only;
  const fs::path dir = folder.empty() ? fs::path(".") : folder;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (ascii_lower(it->path().extension().string()) != ".asf") continue;
    if (only) return std::nullopt;  // several: do not guess
    only = it->path().string();
  }
  return only;
}

Result<std::unique_ptr<FrameSource>> open_motion(const std::string& path, const MotionOpenOptions& options,
                                                 Warnings& warnings) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    return make_error(ErrorKind::io, SourceLocation{path, 0, 0}, "no such file", "check the path");
  }
  switch (detect_motion_format(path)) {
    case MotionFormat::bvh: {
      BvhOptions bvh = options.bvh;
      if (options.fps) bvh.fps = options.fps;
      return open_bvh(path, bvh);
    }
    case MotionFormat::amc: {
      std::string asf = options.asf;
      if (asf.empty()) {
        const std::optional<std::string> found = find_asf_for_amc(path);
        if (!found) {
          return make_error(ErrorKind::bad_usage, SourceLocation{path, 0, 0},
                            "an AMC file needs its ASF skeleton, and none was found by CMU naming "
                            "(07_01.amc -> 07.asf in the same or the parent folder)",
                            "give it with --asf FILE");
        }
        asf = *found;
      }
      Result<AsfSkeleton> skeleton = options.asf_cache ? options.asf_cache->read(asf, warnings) : read_asf(asf, warnings);
      if (!skeleton) return std::move(skeleton).error();
      AmcOptions amc = options.amc;
      if (options.fps) amc.fps = options.fps;
      return open_amc(path, std::move(skeleton).value(), amc);
    }
    case MotionFormat::asf:
      return make_error(ErrorKind::bad_usage, SourceLocation{path, 0, 0},
                        "this is an ASF skeleton, not a motion",
                        fmt::format("give the AMC motion file and this skeleton: FILE.amc --asf {}", path));
    case MotionFormat::unknown: break;
  }
  return make_error(ErrorKind::bad_input, SourceLocation{path, 0, 0},
                    "not a motion file this tool reads (BVH, or AMC with its ASF)",
                    "BVH files start with HIERARCHY; AMC files are named .amc");
}

}  // namespace keypose
