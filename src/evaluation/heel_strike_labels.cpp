// The walk and run rule of labelling_rules.hpp: heel strikes of both feet.
#include "keypose/evaluation/gait_events.hpp"
#include "keypose/evaluation/labelling_rules.hpp"

namespace keypose {

Result<std::vector<LabelledFrame>> label_heel_strikes(const LabellingMotion& motion) {
  Result<HeelStrikes> strikes = detect_heel_strikes(motion);
  if (!strikes) return std::move(strikes).error();
  std::vector<LabelledFrame> out;
  for (const HeelStrike& s : strikes->strikes) out.push_back({s.frame, s.left ? "left heel strike" : "right heel strike"});
  return out;
}

}  // namespace keypose
