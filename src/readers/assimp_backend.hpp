// Internal to the scene readers: the only code that calls into Assimp, behind a table of two
// functions. Programs that read FBX and glTF in every run (the Python module, the fuzz
// targets) link it in (the keypose_assimp_backend object library); the others, the `keypose`
// command first, load it from the plugin libkeypose_assimp.so the first time a scene is read
// (assimp_loader.cpp), so that a run on BVH or AMC does not pay for loading Assimp (about 4 ms
// and 300 page faults of relocations at every start).
#pragma once

#include <string>

struct aiScene;

namespace keypose::readers_detail {

struct AssimpBackend {
  int version;  ///< assimp_backend_version: the plugin and the program were built together.
  /// Imports `bytes`, the file `name` (which names it to Assimp; with allow_disk, the files it
  /// refers to, such as a glTF's buffers, are read from beside it). Returns the scene and sets
  /// `owner`, to be given to release() when done with it; or returns nullptr and sets `failure`.
  const aiScene* (*import)(const std::string& bytes, const std::string& name, bool allow_disk, void** owner,
                           std::string* failure);
  void (*release)(void* owner);
};

inline constexpr int assimp_backend_version = 1;

}  // namespace keypose::readers_detail

/// The backend, from assimp_backend.cpp (a weak reference where the program may not link it).
extern "C" const keypose::readers_detail::AssimpBackend* keypose_assimp_backend();
