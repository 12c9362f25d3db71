#include "keypose/methods/uniform_method.hpp"

#include "keypose/methods/method_parameters.hpp"
#include "keypose/methods/plain_keypose.hpp"

namespace keypose {

std::vector<std::size_t> uniform_frames(std::size_t first_frame, std::size_t frame_count, std::size_t k) {
  std::vector<std::size_t> out;
  out.reserve(k);
  for (std::size_t i = 0; i < k; ++i) out.push_back(first_frame + (2 * i + 1) * frame_count / (2 * k));
  return out;
}

Result<std::unique_ptr<KeyposeMethod>> UniformMethod::create(const MethodParameters& p) {
  if (Status st = check_parameters("uniform", p, {"count"}); !st) return std::move(st).error();
  Result<std::optional<std::size_t>> count = count_parameter("uniform", p, "count", 1);
  if (!count) return std::move(count).error();
  return std::unique_ptr<KeyposeMethod>(new UniformMethod(*count));
}

std::string UniformMethod::label() const {
  return count_ ? "Uniform " + std::to_string(*count_) : std::string("Uniform");
}

nlohmann::ordered_json UniformMethod::settings() const {
  nlohmann::ordered_json j;
  j["method"] = "uniform";
  j["count"] = count_ ? nlohmann::ordered_json(*count_) : nlohmann::ordered_json(nullptr);
  j["count_source"] = count_ ? "parameter" : "request (eval: number of ground-truth keyposes)";
  j["placement"] = "centres of count equal segments of the kept frames";
  return j;
}

Result<std::vector<Keypose>> UniformMethod::extract(const MotionAnalysis& analysis,
                                                    const MethodRequest& request) const {
  Result<std::size_t> k = requested_count("uniform", count_, request);
  if (!k) return std::move(k).error();
  const std::size_t first = std::min(analysis.first_frame, analysis.frame_count);
  const std::size_t kept = analysis.frame_count - first;
  if (*k > kept) {
    return make_error(ErrorKind::bad_usage, {}, "uniform: " + std::to_string(*k) + " keyposes asked of " +
                                                    std::to_string(kept) + " frames");
  }
  std::vector<Keypose> out;
  for (std::size_t frame : uniform_frames(first, kept, *k)) out.push_back(plain_keypose(analysis, frame));
  return out;
}

}  // namespace keypose
