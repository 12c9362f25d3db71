// The Charleston rule of labelling_rules.hpp: foot-up events, named by the foot's position.
#include <algorithm>
#include <cmath>

#include "keypose/evaluation/kinematic_signals.hpp"
#include "keypose/evaluation/labelling_rules.hpp"

namespace keypose {

Result<std::vector<LabelledFrame>> label_charleston(const LabellingMotion& motion) {
  const double bh = motion.body_height;
  std::vector<LabelledFrame> out;
  for (bool left : {true, false}) {
    const std::size_t ankle = track_index(left ? BodyPoint::left_ankle : BodyPoint::right_ankle);
    const std::vector<Vec3> p = track_positions(motion, ankle);
    std::vector<double> height(p.size());
    for (std::size_t f = 0; f < p.size(); ++f) height[f] = p[f].y;
    for (std::size_t f : prominent_maxima(height, motion.first_frame, motion.frame_count, 0.05 * bh)) {
      const Vec3 forward = facing_direction(motion, f);
      const Vec3 leftward = cross(Vec3{0, 1, 0}, forward);  // up x forward = the body's left
      const Vec3 rel = motion.at(f, ankle) - motion.at(f, track_index(Track::pelvis));
      const double ahead = dot(rel, forward);
      const double lateral = dot(rel, leftward) * (left ? 1.0 : -1.0);  // > 0 on the foot's own side
      std::string kind;
      if (ahead >= 0.05 * bh && knee_angle_degrees(motion, f, left) >= 140) kind = "kick";
      else if (lateral < 0) kind = "crossed";
      else if (ahead >= 0.05 * bh) kind = "foot forward";
      else if (ahead <= -0.05 * bh) kind = "foot backward";
      else kind = "foot up";
      out.push_back({f, std::string(left ? "left " : "right ") + kind});
    }
  }
  std::sort(out.begin(), out.end(), [](const LabelledFrame& a, const LabelledFrame& b) { return a.frame < b.frame; });
  return out;
}

}  // namespace keypose
