#include "assimp_loader.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <vector>

// Linked in by the programs that want it (the keypose_assimp_backend objects), else null.
#pragma weak keypose_assimp_backend

namespace keypose::readers_detail {

namespace {

namespace fs = std::filesystem;

/// Where the plugin may be, in order: beside the program's installed layout (bin/ and
/// lib/keypose/, however the tree was moved), where it is installed, where it was built.
std::vector<fs::path> plugin_places() {
  std::vector<fs::path> places;
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(program.parent_path() / KEYPOSE_PLUGIN_DIR_FROM_BINDIR / KEYPOSE_ASSIMP_PLUGIN_NAME);
  places.emplace_back(fs::path(KEYPOSE_PLUGIN_INSTALL_DIR) / KEYPOSE_ASSIMP_PLUGIN_NAME);
  places.emplace_back(KEYPOSE_ASSIMP_PLUGIN_BUILT);
  return places;
}

struct Loaded {
  const AssimpBackend* backend = nullptr;
  std::string problem;  ///< Why there is none.
};

Loaded load() {
  if (keypose_assimp_backend != nullptr) return {keypose_assimp_backend(), {}};
  Loaded out;
  std::string looked;
  for (const fs::path& place : plugin_places()) {
    looked += (looked.empty() ? "" : ", ") + place.string();
    std::error_code ec;
    if (!fs::exists(place, ec)) continue;
    // Kept loaded for the rest of the process: scenes read from it may live until the end.
    void* library = dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      out.problem = place.string() + " does not load: " + dlerror();
      return out;
    }
    using Entry = const AssimpBackend* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(library, "keypose_assimp_backend"));
    const AssimpBackend* backend = entry != nullptr ? entry() : nullptr;
    if (backend == nullptr || backend->version != assimp_backend_version) {
      out.problem = place.string() + " is not this keypose's Assimp plugin (another version)";
      return out;
    }
    out.backend = backend;
    return out;
  }
  out.problem = "keypose's Assimp plugin " KEYPOSE_ASSIMP_PLUGIN_NAME " is not installed (looked in " + looked + ")";
  return out;
}

}  // namespace

Result<const AssimpBackend*> assimp_backend(const std::string& file) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (loaded.backend == nullptr) {
    return make_error(ErrorKind::io, SourceLocation{file, 0, 0}, "cannot read FBX or glTF: " + loaded.problem,
                      "reinstall keypose (cmake --install), which installs the plugin with the program");
  }
  return loaded.backend;
}

}  // namespace keypose::readers_detail
