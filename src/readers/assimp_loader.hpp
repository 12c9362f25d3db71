// Internal to the scene readers: the Assimp backend (assimp_backend.hpp), linked into the
// program or else loaded from the plugin libkeypose_assimp.so on first use.
#pragma once

#include <string>

#include "assimp_backend.hpp"
#include "keypose/core/error.hpp"

namespace keypose::readers_detail {

/// The backend; an error naming `file` (the scene being read) and where the plugin was looked
/// for when it is neither linked in nor found.
[[nodiscard]] Result<const AssimpBackend*> assimp_backend(const std::string& file);

}  // namespace keypose::readers_detail
