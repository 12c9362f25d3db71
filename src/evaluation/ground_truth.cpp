#include "keypose/evaluation/ground_truth.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace keypose {

namespace {

Error bad(const std::string& file, std::string message, std::string hint = {}) {
  return make_error(ErrorKind::bad_input, SourceLocation{file, 0, 0}, std::move(message), std::move(hint));
}

}  // namespace

Result<GroundTruth> parse_ground_truth(std::string_view text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    return bad(file, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "keypose-groundtruth") {
    return bad(file, "not a keypose ground-truth file", R"(expected "format": "keypose-groundtruth")");
  }
  GroundTruth gt;
  gt.file = file;
  try {
    gt.trial = j.at("trial").get<std::string>();
    gt.category = j.at("category").get<std::string>();
    gt.periodic = j.at("periodic").get<bool>();
    const std::filesystem::path folder = std::filesystem::path(file).parent_path();
    auto resolve = [&](const std::string& p) {
      return std::filesystem::path(p).is_absolute() || folder.empty() ? p : (folder / p).lexically_normal().string();
    };
    gt.motion_file = resolve(j.at("motion_file").get<std::string>());
    if (j.contains("skeleton_file") && !j["skeleton_file"].is_null()) {
      gt.skeleton_file = resolve(j["skeleton_file"].get<std::string>());
    }
    gt.fps = j.at("fps").get<double>();
    gt.criterion = j.at("criterion").get<std::string>();
    gt.labelling = j.at("labelling").get<std::string>();
    gt.frame_indexing = j.at("frame_indexing").get<std::string>();
    for (const auto& k : j.at("keyposes")) {
      GroundTruthKeypose g;
      g.frame = k.at("frame").get<std::size_t>();
      g.label = k.value("label", "");
      gt.keyposes.push_back(std::move(g));
    }
  } catch (const nlohmann::json::exception& e) {
    return bad(file, std::string("malformed ground truth: ") + e.what(), "see data/groundtruth/README.md for the format");
  }
  if (!(gt.fps > 0)) return bad(file, "\"fps\" must be positive");
  for (std::size_t i = 1; i < gt.keyposes.size(); ++i) {
    if (gt.keyposes[i].frame <= gt.keyposes[i - 1].frame) {
      return bad(file, "keypose frames must increase (frame " + std::to_string(gt.keyposes[i].frame) + " follows " +
                           std::to_string(gt.keyposes[i - 1].frame) + ")");
    }
  }
  return gt;
}

Result<GroundTruth> read_ground_truth(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorKind::io, SourceLocation{path, 0, 0}, "cannot open the ground-truth file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_ground_truth(s.str(), path);
}

std::string format_ground_truth(const GroundTruth& truth, const std::string& folder) {
  auto relative = [&](const std::string& path) {
    if (path.empty()) return nlohmann::ordered_json(nullptr);
    const std::filesystem::path base = folder.empty() ? std::filesystem::path(".") : std::filesystem::path(folder);
    return nlohmann::ordered_json(
        std::filesystem::absolute(path).lexically_normal().lexically_relative(std::filesystem::absolute(base).lexically_normal()).generic_string());
  };
  nlohmann::ordered_json j;
  j["format"] = "keypose-groundtruth";
  j["version"] = 1;
  j["trial"] = truth.trial;
  j["category"] = truth.category;
  j["periodic"] = truth.periodic;
  j["motion_file"] = relative(truth.motion_file);
  j["skeleton_file"] = relative(truth.skeleton_file);
  j["fps"] = truth.fps;
  j["criterion"] = truth.criterion;
  j["labelling"] = truth.labelling;
  j["frame_indexing"] = truth.frame_indexing;
  j["keyposes"] = nlohmann::ordered_json::array();
  for (const GroundTruthKeypose& k : truth.keyposes) {
    nlohmann::ordered_json e;
    e["frame"] = k.frame;
    e["label"] = k.label;
    j["keyposes"].push_back(std::move(e));
  }
  return j.dump(2) + "\n";
}

double mean_interval_seconds(const GroundTruth& truth) {
  if (truth.keyposes.size() < 2) return 0;
  const double span = static_cast<double>(truth.keyposes.back().frame - truth.keyposes.front().frame);
  return span / static_cast<double>(truth.keyposes.size() - 1) / truth.fps;
}

}  // namespace keypose
