// Outputs are never half-written: data goes to a temporary file in the target's folder,
// is flushed to disk, and is renamed over the target in one step.
#pragma once

#include <string>
#include <string_view>

#include "keypose/core/error.hpp"

namespace keypose {

/// Writes `content` to `path` atomically. On failure nothing is left behind and the
/// previous file, if any, is untouched.
[[nodiscard]] Status write_file_atomically(const std::string& path, std::string_view content);

/// Removes temporary files this process is writing; safe to call from a signal handler.
void remove_temporary_files_now();

}  // namespace keypose
