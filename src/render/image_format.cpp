#include "keypose/render/image_format.hpp"

#include <algorithm>
#include <filesystem>

namespace keypose {

Result<ImageFormat> image_format_for_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) {
    return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  });
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".svg") return ImageFormat::svg;
  return make_error(ErrorKind::bad_usage, {}, "cannot tell the picture format from '" + path + "'",
                    "name the output .png or .svg");
}

}  // namespace keypose
