#include "scene_import.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "assimp_loader.hpp"
#include "fbx_syntax.hpp"
#include "gltf_buffers.hpp"
#include "gltf_interpolation.hpp"
#include "keypose/core/file_names.hpp"
#include "keypose/io/input_file.hpp"
#include "scene_structure.hpp"

namespace keypose::readers_detail {

namespace {

namespace fs = std::filesystem;

Error file_error(ErrorKind kind, const std::string& file, std::string message, std::string hint = {}) {
  return make_error(kind, SourceLocation{file, 0, 0}, std::move(message), std::move(hint));
}

/// What the extension promises; unknown for other names (then the content decides).
SceneFormat format_by_extension(const std::string& name, bool& is_fbx) {
  const std::string ext = ascii_lower(fs::path(name).extension().string());
  is_fbx = ext == ".fbx";
  if (ext == ".gltf") return SceneFormat::gltf_json;
  if (ext == ".glb") return SceneFormat::glb;
  return SceneFormat::unknown;
}

Status check_name_and_content(const std::string& name, SceneFormat content) {
  bool named_fbx = false;
  const SceneFormat named = format_by_extension(name, named_fbx);
  const bool content_fbx = content == SceneFormat::fbx_binary || content == SceneFormat::fbx_ascii;
  if (named_fbx && !content_fbx) {
    if (content != SceneFormat::unknown) {
      return file_error(ErrorKind::bad_input, name,
                        fmt::format("named .fbx, but the content is {}", scene_format_name(content)),
                        content == SceneFormat::glb ? "rename it to .glb" : "rename it to .gltf");
    }
    return file_error(
        ErrorKind::bad_input, name,
        "not an FBX file: it starts neither with 'Kaydara FBX Binary' nor with an ASCII FBX header",
        "is it another format renamed to .fbx? keypose reads FBX (binary or ASCII), glTF 2.0, BVH and ASF/AMC");
  }
  if (named != SceneFormat::unknown && content != named) {
    if (content == SceneFormat::unknown) {
      return file_error(ErrorKind::bad_input, name,
                        named == SceneFormat::glb ? "not a GLB file: it does not start with the magic 'glTF'"
                                                  : "not a glTF file: no JSON object with an \"asset\" near its start",
                        "is it another format renamed? keypose reads glTF 2.0 (.gltf, .glb), FBX, BVH and ASF/AMC");
    }
    return file_error(
        ErrorKind::bad_input, name,
        fmt::format("named {}, but the content is {}", fs::path(name).extension().string(), scene_format_name(content)),
        content_fbx ? "rename it to .fbx" : (content == SceneFormat::glb ? "rename it to .glb" : "rename it to .gltf"));
  }
  if (content == SceneFormat::unknown) {
    return file_error(
        ErrorKind::bad_input, name, "neither FBX nor glTF content",
        "FBX files start with 'Kaydara FBX Binary' or '; FBX', glTF with '{' (an \"asset\" object) or 'glTF'");
  }
  return {};
}

std::uint64_t read_le(const std::string& bytes, std::size_t at, int size) {
  std::uint64_t v = 0;
  for (int i = size - 1; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

/// Deepest record nesting of a binary FBX, following the record headers without trusting
/// them: where they make no sense the walk stops and Assimp reports the damage, except for a
/// record whose properties run past its end, on which Assimp 5.2.5's pointer arithmetic
/// overflows and an assertion aborts the process: `problem` says so.
int binary_fbx_depth(const std::string& bytes, std::optional<std::string>& problem) {
  constexpr std::size_t header = 27;
  if (bytes.size() < header) return 0;
  const auto version = static_cast<std::uint32_t>(read_le(bytes, 23, 4));
  const bool wide = version >= 7500;
  const int word = wide ? 8 : 4;
  const std::size_t record_header = 3 * static_cast<std::size_t>(word) + 1;
  const std::size_t sentinel = record_header;
  std::vector<std::uint64_t> ends;
  int deepest = 0;
  std::uint64_t pos = header;
  for (;;) {
    const std::uint64_t region_end = ends.empty() ? bytes.size() : ends.back() - sentinel;
    if (pos >= region_end) {
      if (ends.empty()) break;
      pos = ends.back();
      ends.pop_back();
      continue;
    }
    if (pos + record_header > bytes.size()) break;
    const std::uint64_t end = read_le(bytes, pos, word);
    const std::uint64_t prop_length = read_le(bytes, pos + 2 * static_cast<std::size_t>(word), word);
    const std::uint64_t name_length = static_cast<unsigned char>(bytes[pos + 3 * static_cast<std::size_t>(word)]);
    if (end == 0 || end > bytes.size() || end <= pos) break;
    const std::uint64_t content = pos + record_header + name_length + prop_length;
    if (content > end || prop_length > bytes.size()) {
      problem = fmt::format("the record at byte {} says its properties take {} bytes, past its end at byte {}", pos,
                            prop_length, end);
      break;
    }
    if (content < end) {
      if (end - content < sentinel) break;
      ends.push_back(end);
      deepest = std::max(deepest, static_cast<int>(ends.size()));
      if (deepest > scene_max_nesting) break;
      pos = content;
    } else {
      pos = end;
    }
  }
  return deepest;
}

/// Deepest nesting of { } (and [ ] for JSON) outside strings and, for FBX, comments.
int text_depth(std::string_view text, bool json) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (json && c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (!json && c == ';') {
      const std::size_t eol = text.find('\n', i);
      if (eol == std::string_view::npos) break;
      i = eol;
    } else if (c == '{' || (json && c == '[')) {
      deepest = std::max(deepest, ++depth);
      if (deepest > scene_max_nesting) break;
    } else if (c == '}' || (json && c == ']')) {
      depth = std::max(0, depth - 1);
    }
  }
  return deepest;
}

/// Checks the bytes (format, nesting, hierarchy) before Assimp sees them, then imports them;
/// other files (external glTF buffers) come from disk only when reading from a path.
Result<ImportedScene> import_checked(std::string bytes, const std::string& name, bool allow_disk) {
  const SceneFormat format = sniff_scene_format(std::string_view(bytes).substr(0, scene_sniff_bytes));
  if (Status st = check_name_and_content(name, format); !st) return std::move(st).error();

  ImportedScene out;
  out.format = format;
  out.file = name;
  const bool gltf = format == SceneFormat::gltf_json || format == SceneFormat::glb;
  GlbChunks chunks;
  if (format == SceneFormat::glb) {
    if (const std::optional<std::string> problem = glb_problem(bytes, chunks)) {
      return file_error(ErrorKind::bad_input, name, *problem, "the file is truncated or damaged");
    }
  }
  const std::string_view json = format == SceneFormat::glb ? chunks.json : std::string_view(bytes);
  std::optional<std::string> record_problem;
  const int depth = format == SceneFormat::fbx_binary  ? binary_fbx_depth(bytes, record_problem)
                    : format == SceneFormat::fbx_ascii ? text_depth(bytes, false)
                                                       : text_depth(json, true);
  if (depth > scene_max_nesting) {
    return file_error(ErrorKind::bad_input, name,
                      fmt::format("the file nests its structure more than {} levels deep", scene_max_nesting),
                      "exporters write less than 10 levels: the file is damaged or was not written by a DCC tool");
  }
  if (record_problem) return file_error(ErrorKind::bad_input, name, *record_problem, "the file is damaged");
  if (format == SceneFormat::fbx_ascii) {
    if (const std::optional<std::string> problem = ascii_fbx_syntax_problem(bytes)) {
      return file_error(ErrorKind::bad_input, name, *problem,
                        "the file is damaged or cut short: is it a whole ASCII FBX export?");
    }
  }
  if (gltf) out.gltf = parse_gltf_structure(json);
  const std::optional<std::string> hierarchy =
      gltf ? gltf_hierarchy_problem(out.gltf) : fbx_hierarchy_problem(bytes, format == SceneFormat::fbx_binary);
  if (hierarchy) return file_error(ErrorKind::bad_input, name, *hierarchy, "the file is damaged");
  if (gltf) {
    if (const std::optional<std::string> problem =
            gltf_buffer_problem(out.gltf, chunks.bin_bytes, bytes.size(), name, allow_disk)) {
      return file_error(ErrorKind::bad_input, name, *problem, "the file is truncated or damaged");
    }
  }

  Result<const AssimpBackend*> backend = assimp_backend(name);
  if (!backend) return std::move(backend).error();
  void* owner = nullptr;
  std::string failure;
  const aiScene* scene = (*backend)->import(bytes, name, allow_disk, &owner, &failure);
  if (scene == nullptr) {
    if (failure == "out of memory") return out_of_memory_error(name);
    if (failure.size() > 300) failure = failure.substr(0, 300) + "...";
    const bool old_fbx = failure.find("old format version") != std::string::npos;
    return file_error(ErrorKind::bad_input, name,
                      fmt::format("Assimp cannot read this {} file: {}", scene_format_name(format),
                                  failure.empty() ? "no reason given" : failure),
                      old_fbx ? "re-export it as FBX 2011 (FBX 7.1) or later, e.g. with Blender"
                              : "the file may be truncated or damaged: does it open in Blender?");
  }
  out.owner = std::shared_ptr<void>(owner, (*backend)->release);
  if (scene->mRootNode == nullptr) {
    return file_error(ErrorKind::bad_input, name, "the file has no node hierarchy", "it holds no skeleton to read");
  }
  out.scene = scene;
  return out;
}

}  // namespace

Result<ImportedScene> import_scene_file(const std::string& path) {
  Result<std::string> bytes = read_input_file(path, scene_max_file_bytes, "the file",
                                              "export the animation alone, without meshes and textures");
  if (!bytes) return std::move(bytes).error();
  return import_checked(std::move(bytes).value(), path, true);
}

Result<ImportedScene> import_scene_bytes(std::string bytes, const std::string& name) {
  if (bytes.size() > scene_max_file_bytes) {
    return file_error(ErrorKind::bad_input, name, "the input is larger than this reader takes",
                      "export the animation alone, without meshes and textures");
  }
  return import_checked(std::move(bytes), name, false);
}

}  // namespace keypose::readers_detail
