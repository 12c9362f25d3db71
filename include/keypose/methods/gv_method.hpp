// The paper's method as a KeyposeMethod: extrema of the GV curve (see core/gv_keyposes.hpp).
#pragma once

#include <memory>

#include "keypose/core/gv_keyposes.hpp"
#include "keypose/methods/keypose_method.hpp"

namespace keypose {

class GvMethod final : public KeyposeMethod {
 public:
  explicit GvMethod(GvKeyposeSettings settings) : settings_(settings) {}
  /// Parameters: mode=max|min|both, smooth=SECONDS, prominence=LN_GV, literal=true|false.
  [[nodiscard]] static Result<std::unique_ptr<KeyposeMethod>> create(const MethodParameters& parameters);

  [[nodiscard]] std::string name() const override { return "gv"; }
  [[nodiscard]] std::string label() const override;
  [[nodiscard]] nlohmann::ordered_json settings() const override;
  [[nodiscard]] bool needs_body_points() const override { return false; }
  [[nodiscard]] Result<std::vector<Keypose>> extract(const MotionAnalysis& analysis,
                                                     const MethodRequest& request) const override;
  [[nodiscard]] const GvKeyposeSettings& gv_settings() const { return settings_; }

 private:
  GvKeyposeSettings settings_;
};

}  // namespace keypose
