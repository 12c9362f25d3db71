// Internal to the readers: keywords compare without ASCII case (BVH `End Site` / `END SITE`,
// ASF `:bonedata` / `:BONEDATA`); names stay as written.
#pragma once

#include <string>
#include <string_view>

namespace keypose::readers_detail {

/// `text` with ASCII A-Z turned to a-z; other bytes (UTF-8 included) unchanged.
[[nodiscard]] inline std::string ascii_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

}  // namespace keypose::readers_detail
