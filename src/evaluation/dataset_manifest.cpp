#include "keypose/evaluation/dataset_manifest.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace keypose {

namespace {

/// Line and column (1-based) of byte `offset` in `text`.
SourceLocation locate(std::string_view text, std::size_t offset, const std::string& file) {
  SourceLocation where{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

/// Where the k-th occurrence of `"trial"` as a key starts: the entry of trial k, for messages.
SourceLocation trial_location(std::string_view text, std::size_t k, const std::string& file) {
  std::size_t pos = text.find("\"trials\"");
  for (std::size_t i = 0; pos != std::string_view::npos; ++i) {
    pos = text.find("\"trial\"", pos + 1);
    if (pos == std::string_view::npos) break;
    if (i == k) return locate(text, pos, file);
  }
  return SourceLocation{file, 0, 0};
}

}  // namespace

Result<DatasetManifest> parse_dataset_manifest(std::string_view text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    return make_error(ErrorKind::bad_input, locate(text, byte, file), "not valid JSON", "the parser said: " + std::string(e.what()));
  }
  if (!j.is_object() || j.value("format", "") != "keypose-dataset") {
    return make_error(ErrorKind::bad_input, SourceLocation{file, 1, 1}, "not a keypose dataset manifest",
                      R"(expected "format": "keypose-dataset"; see data/manifests/README.md)");
  }
  DatasetManifest m;
  m.file = file;
  m.name = j.value("name", std::filesystem::path(file).stem().string());
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  auto resolve = [&](const std::string& p) {
    return std::filesystem::path(p).is_absolute() || folder.empty() ? p : (folder / p).lexically_normal().string();
  };
  if (!j.contains("trials") || !j["trials"].is_array() || j["trials"].empty()) {
    return make_error(ErrorKind::bad_input, SourceLocation{file, 1, 1}, "\"trials\" must be a non-empty array");
  }
  for (std::size_t k = 0; k < j["trials"].size(); ++k) {
    const nlohmann::json& t = j["trials"][k];
    DatasetTrial d;
    d.where = trial_location(text, k, file);
    try {
      d.trial = t.at("trial").get<std::string>();
      d.category = t.at("category").get<std::string>();
      d.motion_file = resolve(t.at("motion_file").get<std::string>());
      if (t.contains("skeleton_file") && !t["skeleton_file"].is_null()) d.skeleton_file = resolve(t["skeleton_file"].get<std::string>());
      d.ground_truth = resolve(t.at("ground_truth").get<std::string>());
      if (t.contains("fps") && !t["fps"].is_null()) d.fps = t["fps"].get<double>();
    } catch (const nlohmann::json::exception& e) {
      return make_error(ErrorKind::bad_input, d.where, "trial " + std::to_string(k + 1) + ": " + e.what(),
                        "each trial needs trial, category, motion_file, ground_truth (skeleton_file and fps optional)");
    }
    if (d.fps && !(*d.fps > 0)) {
      return make_error(ErrorKind::bad_input, d.where, "trial " + d.trial + ": \"fps\" must be positive");
    }
    m.trials.push_back(std::move(d));
  }
  return m;
}

Result<DatasetManifest> read_dataset_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorKind::io, SourceLocation{path, 0, 0}, "cannot open the dataset manifest");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_dataset_manifest(s.str(), path);
}

}  // namespace keypose
